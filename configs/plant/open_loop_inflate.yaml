# Open loop: muscle 4 (raises θ_Y) fully inflated, muscle 3 exhausted, from atmosphere.
# θ_Y runs onto its +40° end stop in about 0.5 s; θ_X stays at 0.
#   pneuma run configs/plant/open_loop_inflate.yaml
tick: 1ms
duration: 3s
seed: 1
blocks:
  duty:  {type: basic.constant, params: {value: [0, 0, 0, 0, 0, 1, 1, 0]}}
  pwm:   {type: valve_pwm.pwm, inputs: {duty: duty.y}}
  wrist:
    type: plant.wrist
    params: {p0: [1.01325bar, 1.01325bar, 1.01325bar, 1.01325bar]}
    inputs: {valves: pwm.valves}
log: {signals: [wrist.theta, wrist.pressure, wrist.length], period: 1ms}
