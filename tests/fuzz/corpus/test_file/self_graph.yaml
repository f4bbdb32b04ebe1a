# A test file that is a graph itself: step.yaml included, its filter made 3x slower and a
# block added (h = 2 f) by the graph's own override mechanism, with the expectations
# beside them. Settle into 1 +- 0.05: 0.3 s ln 20 = 0.899 s after the step.
include: [step.yaml]
blocks:
  f: {params: {tau: 300ms}}
  h: {type: basic.gain, params: {k: 2}, inputs: {u: f.y}}
expect:
  - {settle: f.y, window: [0.5s, 2s], target: 1, band: 0.05, hold: 0.5s, within: 0.9s}
  - {max_error: [h.y, 2], window: [1.9s, 2s], below: 0.02}
  - {max: h.y, below: 2}
#%file step.yaml
# A unit step at 0.5 s through a 100 ms low-pass: the graph the graph-level tests measure
# (tests/graphtest). Settle into 1 ± 0.05: τ·ln 20 = 0.2996 s after the step.
tick: 1ms
duration: 2s
seed: 1
blocks:
  u:
    type: basic.step
    params: {time: 0.5s, initial: 0, final: 1}
  f:
    type: basic.lowpass
    params: {tau: 100ms}
    inputs: {u: u.y}
  lim:
    type: basic.saturation
    params: {lower: -0.5, upper: 0.5}
    inputs: {u: f.y}
  g:
    type: basic.gain
    params: {k: 1}
    inputs: {u: f.y}
swaps:
  - {at: 1s, block: g, params: {k: 2}}
log:
  signals: [u.y, f.y, lim.y, lim.active, g.y]
