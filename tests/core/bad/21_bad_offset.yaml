# expect: 6:13: block 'slow': offset 10 ms must be a whole multiple of the tick (1 ms) smaller than the period (10 ms)
tick: 1ms
blocks:
  slow:
    period: 10ms
    offset: 10ms
    type: basic.sine
