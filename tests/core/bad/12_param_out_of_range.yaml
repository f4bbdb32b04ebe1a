# expect: 6:19: block 'smooth' (basic.lowpass): parameter 'tau': value -5ms is out of range (0, inf) s
tick: 1ms
blocks:
  src: {type: basic.sine}
  smooth:
    params: {tau: -5ms}
    type: basic.lowpass
    inputs: {u: src.y}
