tick: 500us
blocks:
  c: {type: basic.constant, params: {value: [1, 2, 3]}}
  g: {type: basic.gain, period: 1ms, offset: 500us, params: {k: 2, size: 3}, inputs: {u: c.y}}
  d: {type: basic.delay, inputs: {u: "g.y[0]"}}
  p: {type: basic.product, params: {op: /}, inputs: {u1: d.y, u2: 0.5}}
swaps:
  - {at: 5ms, block: g, params: {k: 3}}
  - {at: 6ms, block: p, type: basic.product, params: {op: "*"}}
log: {signals: all, period: 1ms}
