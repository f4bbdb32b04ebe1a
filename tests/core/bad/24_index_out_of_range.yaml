# expect: 8:10: block 'amp': input 'u': index 3 is out of range for 'pos.y' (double[3])
tick: 1ms
blocks:
  pos: {type: basic.constant, params: {value: [1, 2, 3]}}
  amp:
    type: basic.gain
    inputs:
      u: pos.y[3]
