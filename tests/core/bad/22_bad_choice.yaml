# expect: 4:41: parameter 'op': expected one of: *, /; got '+'
tick: 1ms
blocks:
  p: {type: basic.product, params: {op: "+"}, inputs: {u1: 1.0, u2: 2.0}}
