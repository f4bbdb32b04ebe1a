# The outer loop on the ideal position servo with the Hammerstein adaptive impedance
# controller (eq. 8–21), working reading (DESIGN.md §4.6): the fast linear element
# K' = 10 N/mm, C' = 0.06 N·s/mm, M' = 1e-4 N·s²/mm in mm and N, normalised adaptive step,
# monotone static map, α frozen outside contact. Γ of eq. 26 times gamma_scale (x_st and P
# scale with M', so eq. 26's Γ alone barely moves α with this element).
# For the paper's literal controller (K' = C' = M' = 1, unstable at K_e = 10 N/mm, §4.6)
# use servo_hammerstein_paper.yaml.
tick: 1ms
duration: 12s
seed: 1
blocks:
  plan:    {type: trajectory.joint, params: {shape: sine, amplitude: 20deg, omega: 0.5235987755982988}}
  fk_plan: {type: kinematics.forward, inputs: {theta: plan.theta}}
  fk:      {type: kinematics.forward, inputs: {theta: servo.theta}}
  judge:
    type: impedance.judger
    params: {mode: working, enter: 0.2N}
    inputs: {force: servo.force, x_p: fk_plan.s, x: fk.s, x_r: imp.x_r}
  imp:
    type: impedance.hammerstein
    params:
      mode: working
      length_unit: mm
      K_d: 10N/mm
      C_d: 0.06N*s/mm
      M_d: 1e-4N*s^2/mm
      alpha0: [0, 0, 1, 0]
      gamma_rule: eq26
      gamma_scale: 1e6
      outside: freeze
    inputs: {x_p: fk_plan.s, x: fk.s, force: servo.force, force_ref: 3, contact: judge.contact}
  ik:      {type: kinematics.inverse, inputs: {s: imp.x_r}}
  servo:
    type: plant.servo
    params: {env: paper_fixed, tau: 20ms}
    inputs: {theta_ref: ik.theta}
log: {signals: [plan.theta, servo.theta, servo.force, judge.contact, imp.x_r, imp.alpha, imp.force_error]}
