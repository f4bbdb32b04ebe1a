tick: 1ms
duration: 5s
seed: 1
blocks:
  wave: {type: basic.sine, params: {amplitude: 1.5, frequency: 1Hz}}
  amp: {type: basic.gain, params: {k: 2}, inputs: {u: wave.y}}
  limit: {type: basic.saturation, params: {lower: -2, upper: 2}, inputs: {u: amp.y}}
  smooth: {type: basic.lowpass, params: {tau: 50ms}, inputs: {u: limit.y}}
  sampled: {type: basic.zoh, period: 20ms, inputs: {u: smooth.y}}
log: {signals: [wave.y, limit.y, limit.active, smooth.y, sampled.y]}
