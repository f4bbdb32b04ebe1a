# expect: 7:17: type mismatch: block 'amp': input 'u' is double but 'pos.y' is double[3]; select an element with pos.y[i]
tick: 1ms
blocks:
  pos: {type: basic.constant, params: {value: [1, 2, 3]}}
  amp:
    type: basic.gain
    inputs: {u: pos.y}
