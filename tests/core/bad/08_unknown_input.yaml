# expect: 5:46: block 'amp' (basic.gain) has no input 'v'; inputs: u
tick: 1ms
blocks:
  src: {type: basic.sine}
  amp: {type: basic.gain, inputs: {u: src.y, v: src.y}}
