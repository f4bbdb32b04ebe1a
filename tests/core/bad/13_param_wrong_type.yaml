# expect: 4:39: block 'amp' (basic.gain): parameter 'k': expected a number, got 'two'
tick: 1ms
blocks:
  amp: {type: basic.gain, params: {k: two}, inputs: {u: 1.0}}
