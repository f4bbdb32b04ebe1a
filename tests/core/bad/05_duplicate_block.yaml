# expect: 5:3: duplicate block name 'src' (first defined at line 4)
tick: 1ms
blocks:
  src: {type: basic.sine}
  src: {type: basic.step}
