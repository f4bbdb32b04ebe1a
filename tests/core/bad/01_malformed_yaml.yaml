# expect: 6:11: malformed YAML: did not find expected ',' or ']' (while parsing a flow sequence at line 5, column 11)
tick: 1ms
blocks:
  src:
    type: [basic.sine
    params: {amplitude: 1}
