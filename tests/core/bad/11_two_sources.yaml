# expect: 10:7: input 'u' has two sources (the first at line 9); an input takes exactly one
tick: 1ms
blocks:
  a: {type: basic.sine}
  b: {type: basic.step}
  amp:
    type: basic.gain
    inputs:
      u: a.y
      u: b.y
