# expect: 4:15: unknown block type 'valves.pwm' (missing plugin file: no pneuma_valves.so in the plugin search path
tick: 1ms
blocks:
  pwm: {type: valves.pwm}
