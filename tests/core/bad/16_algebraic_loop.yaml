# expect: 6:37: algebraic loop: b.y -> c.u -> c.y -> a.u -> a.y -> b.u -> b.y
tick: 1ms
blocks:
  a: {type: basic.gain, inputs: {u: c.y}}
  b: {type: basic.gain, inputs: {u: a.y}}
  c: {type: basic.gain, inputs: {u: b.y}}
