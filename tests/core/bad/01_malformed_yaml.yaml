# expect: 6:11: malformed YAML: end of sequence flow not found
tick: 1ms
blocks:
  src:
    type: [basic.sine
    params: {amplitude: 1}
