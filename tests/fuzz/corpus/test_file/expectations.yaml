graph: step.yaml
expect:
  - {max: f.y, below: 1.0, above: 0.99}
  - {min: f.y, window: [0.6s, 2s], above: 0.6}
  - {abs: lim.y, below: 0.5}
  - {rms_error: [f.y, u.y], window: [1.5s, 2s], below: 0.01}
  - {max_error: [lim.y, 0.5], while: lim.active, below: 1e-12}
  - {settle: f.y, target: 1, band: 0.05, hold: 0.5s, within: 0.31s}
  - {no_fault: true}
  - {not_tripped: lim.active, window: [0s, 0.5s]}
  - {tripped: lim.active}
  - {swap: g, window: [0.9s, 1.1s]}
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
