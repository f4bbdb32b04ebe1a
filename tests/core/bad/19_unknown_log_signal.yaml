# expect: 6:20: log: block 'src' has no output 'x'; outputs: y
tick: 1ms
blocks:
  src: {type: basic.sine}
log:
  signals: [src.y, src.x]
