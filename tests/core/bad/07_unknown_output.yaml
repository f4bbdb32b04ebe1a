# expect: 6:56: block 'src' (basic.sine) has no output 'z'; outputs: y (double)
tick: 1ms
blocks:
  src: {type: basic.sine}
  amp: {type: basic.gain, inputs: {u: src.y}}
  neg: {type: basic.gain, params: {k: -1}, inputs: {u: src.z}}
