tick: 500us
duration: 10ms
seed: 7
on_nan: ignore
control_socket: ctl.sock
realtime: {overrun: catch_up, max_late: 2ms, priority: 50, cpu: 0}
roles: {force: lim.y, ref: "c.y[1]"}
blocks:
  c: {type: basic.constant, params: {value: [1, 2.5e-1, -3]}}
  lim: {type: basic.saturation, params: {lower: -1, upper: 1}, inputs: {u: "c.y[2]"}}
log: {signals: [lim.active], file: out.csv}
