include: [base.yaml]
blocks:
  amp: {params: {k: 3}}
  out: {type: basic.sum, params: {signs: "+-"}, inputs: {u1: amp.y, u2: src.y}}
log: {signals: all, period: 2ms}
#%set amp.k=4
#%set duration=2s
#%set realtime.overrun=stop
#%file base.yaml
tick: 1ms
duration: 1s
blocks:
  src: {type: basic.step, params: {time: 0.5s, initial: 0, final: 1}}
  amp: {type: basic.gain, params: {k: 2}, inputs: {u: src.y}}
