# The paper's outer loop without pneumatics, open loop: the ideal servo follows the
# planned θ_Y = π/9 sin(πt/6) (paper §IV) with a 20 ms lag and presses the fixed
# environment at (15, 0, 98.87) mm, K_e = 10 N/mm: F = K_e·penetration while θ_Y > 8.63°.
#   pneuma run configs/plant/servo_paper_fixed.yaml
tick: 1ms
duration: 12s
seed: 1
blocks:
  plan:  {type: trajectory.joint, params: {shape: sine}}
  servo: {type: plant.servo, params: {env: paper_fixed, response: first_order, tau: 20ms}, inputs: {theta_ref: plan.theta}}
  enc:   {type: sensors.angle, inputs: {theta: servo.theta}}
  ft:    {type: sensors.ft, inputs: {wrench: servo.wrench}}
log: {signals: [plan.theta, servo.theta, servo.force, servo.penetration, servo.in_contact, enc.theta, ft.force], period: 1ms}
