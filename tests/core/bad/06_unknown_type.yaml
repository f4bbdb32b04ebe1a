# expect: 4:15: unknown block type 'basic.gian'; known types: basic.chirp, basic.constant, basic.delay, basic.gain
tick: 1ms
blocks:
  amp: {type: basic.gian, params: {k: 2}}
