# expect: 5:5: unknown key 'parms' in block 'src'
tick: 1ms
blocks:
  src:
    parms: {amplitude: 1}
    type: basic.sine
