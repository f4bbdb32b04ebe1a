tick: 500us
duration: 10ms
seed: 7
on_nan: ignore
control_socket: ctl.sock
realtime: {overrun: catch_up, max_late: 2ms, priority: 50, cpu: 0}
roles: {force: lim.y, ref: "c.y[1]"}
blocks:
  c: {type: basic.constant, params: {value: [1, 2.5e-1, -3]}}
  g: {type: basic.gain, period: 1ms, offset: 500us, params: {k: 2, size: 3}, inputs: {u: c.y}}
  lim: {type: basic.saturation, params: {lower: -1, upper: 1}, inputs: {u: "g.y[2]"}}
  d: {type: basic.delay, inputs: {u: lim.y}}
  p: {type: basic.product, inputs: {u1: d.y, u2: 0.5}}
swaps:
  - {at: 5ms, block: g, params: {k: 3}}
  - {at: 6ms, block: lim, type: basic.saturation, params: {upper: 2}}
log: {signals: [g.y, lim.active, p.y], file: out.csv}
