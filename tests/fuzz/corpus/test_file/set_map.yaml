graph: g.yaml
set: {amp.k: 3, src.time: 50ms}
expect: [{no_fault: true}, {min: amp.y, above: -1}]
#%file g.yaml
tick: 1ms
duration: 200ms
blocks:
  src: {type: basic.step}
  amp: {type: basic.gain, inputs: {u: src.y}}
