# expect: 4:47: parameter 'frequency': unit 'mm' (length) does not convert to 'Hz' (frequency)
tick: 1ms
blocks:
  src: {type: basic.sine, params: {frequency: 3mm}}
