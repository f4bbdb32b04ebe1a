# expect: 2:1: unknown key 'tik' in the graph; expected one of
tik: 1ms
blocks:
  src: {type: basic.sine}
