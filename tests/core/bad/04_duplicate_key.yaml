# expect: 3:1: duplicate key 'tick' (first given at line 2)
tick: 1ms
tick: 2ms
blocks:
  src: {type: basic.sine}
