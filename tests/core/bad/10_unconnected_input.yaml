# expect: 4:3: block 'amp': input 'u' (double) is not connected
tick: 1ms
blocks:
  amp: {type: basic.gain, params: {k: 2}}
