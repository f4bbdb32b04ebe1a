# expect: 5:13: block 'src': period 1500 us is not a positive whole multiple of the tick (1 ms)
tick: 1ms
blocks:
  src:
    period: 1.5ms
    type: basic.sine
