# expect: 4:36: block 'amp' (basic.gain) has no parameter 'gain'; parameters: k, size
tick: 1ms
blocks:
  amp: {type: basic.gain, params: {gain: 2}, inputs: {u: 0.5}}
