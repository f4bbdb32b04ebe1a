# expect: 4:39: block 'amp': input 'u' (double): 'fast' is neither BLOCK.PORT nor a constant of that type
tick: 1ms
blocks:
  amp: {type: basic.gain, inputs: {u: fast}}
