include: [step.yaml]
blocks:
  f: {params: {tau: 300ms}}
  h: {type: basic.gain, params: {k: 2}, inputs: {u: f.y}}
expect:
  - {settle: f.y, window: [0.5s, 2s], target: 1, band: 0.05, hold: 0.5s, within: 0.9s}
  - {max: h.y, below: 2}
#%file step.yaml
tick: 1ms
duration: 2s
seed: 1
blocks:
  u: {type: basic.step, params: {time: 0.5s, initial: 0, final: 1}}
  f: {type: basic.lowpass, params: {tau: 100ms}, inputs: {u: u.y}}
  lim: {type: basic.saturation, params: {lower: -0.5, upper: 0.5}, inputs: {u: f.y}}
  g: {type: basic.gain, params: {k: 1}, inputs: {u: f.y}}
swaps: [{at: 1s, block: g, params: {k: 2}}]
log: {signals: [u.y, f.y, lim.y, lim.active, g.y]}
