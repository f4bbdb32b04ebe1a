graph: g.yaml
set: [amp.k=2, duration=1s]
duration: 500ms
matrix: {amp.k: [1, 2.5], src.final: [1, -1]}
golden: {file: golden/out.csv, signals: [amp.y], tolerance: {amp.y: {abs: 1e-9, rel: 1e-6}}}
expect:
  - {max: amp.y, window: [0.1s, 0.5s], below: 3}
  - {settle: amp.y, target: 2, band: 0.1, hold: 100ms, within: 400ms}
#%file g.yaml
tick: 1ms
blocks:
  src: {type: basic.step, params: {time: 0.1s}}
  amp: {type: basic.gain, inputs: {u: src.y}}
