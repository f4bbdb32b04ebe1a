# expect: 8:33: 'period': '0.1ns' is not a whole number of nanoseconds
# expect: 6:37: parameter 'k': expected a number, got 'x'
# expect: 7:37: input 'u': no block named 'nowhere'
tick: 1ms
blocks:
  a: {type: basic.gain, params: {k: x}, inputs: {u: 1.0}}
  b: {type: basic.gain, inputs: {u: nowhere.y}}
  c: {type: basic.sine, period: 0.1ns}
