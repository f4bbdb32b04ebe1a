tick: 1ms
blocks:
  sq: {type: basic.square, params: {amplitude: 2, frequency: 5Hz, duty: 0.3}}
  ch: {type: basic.chirp, params: {f0: 1Hz, f1: 10Hz, duration: 2s}}
  r: {type: basic.ramp, params: {slope: 2, start: 100ms}}
  lp: {type: basic.lowpass, params: {tau: 20ms}, inputs: {u: sq.y}}
  z: {type: basic.zoh, period: 10ms, inputs: {u: ch.y}}
  a: &a {type: basic.sum, params: {signs: "+++"}, inputs: {u1: lp.y, u2: z.y, u3: r.y}}
  b: *a
