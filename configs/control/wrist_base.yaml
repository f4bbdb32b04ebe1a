# The full closed loop on the simulated pneumatic wrist (DESIGN.md §1, paper Fig. 3):
#   trajectory → forward kinematics → judger → impedance → inverse kinematics (eq. 22)
#   → PSA-MFAC (eq. 23–25) → antagonist PWM → valve PWM → safety supervisor → plant
#   → angle sensor (13 bit), F/T sensor → back to kinematics, judger, impedance, MFAC.
# This file holds the conventional impedance controller (K_d = 10 N/mm) and no
# environment (free space); wrist_conventional.yaml, wrist_hammerstein.yaml and
# wrist_free_space.yaml include it and override what differs.
# MFAC: one loop per axis, paper §IV initial values (η = μ = ve = 1, ρ = λ = 0.1), law in
# degrees, eq. 25 scaled and bounded (mode working).
tick: 1ms
duration: 12s
seed: 1
blocks:
  plan:    {type: trajectory.joint, params: {shape: sine, amplitude: 20deg, omega: 0.5235987755982988}}
  fk_plan: {type: kinematics.forward, inputs: {theta: plan.theta}}
  angle:   {type: sensors.angle, inputs: {theta: wrist.theta}}
  ft:      {type: sensors.ft, inputs: {wrench: wrist.wrench}}
  fk:      {type: kinematics.forward, inputs: {theta: angle.theta}}
  judge:
    type: impedance.judger
    params: {mode: working, enter: 0.3N}
    inputs: {force: ft.force, x_p: fk_plan.s, x: fk.s, x_r: imp.x_r}
  imp:
    type: impedance.conventional
    params: {K_d: 10N/mm, C_d: 0, M_d: 0, law: measured}
    inputs: {x_p: fk_plan.s, x: fk.s, force: ft.force, force_ref: 3, contact: judge.contact}
  ik:
    type: kinematics.inverse
    params: {lever: 100mm, r_x: 25mm, r_y: 25mm, l0: [170mm, 170mm, 170mm, 170mm]}
    inputs: {s: imp.x_r}
  mfac:
    type: mfac.psa
    params: {mode: working, y_unit: deg, eta: 1, mu: 1, rho: 0.1, lambda: 0.1, ve: 1, phi0: 1,
             u_min: -1, u_max: 1, adapt_gain: 1e-6}
    inputs: {theta_ref: ik.theta, theta: angle.theta}
  anta:    {type: valve_pwm.antagonist, inputs: {command: mfac.u}}
  pwm:     {type: valve_pwm.pwm, inputs: {duty: anta.duty}}
  sup:
    type: safety.supervisor
    params: {force_limit: 30N, theta_min: [-35deg, -35deg], theta_max: [35deg, 35deg], safe_state: exhaust}
    inputs: {valves: pwm.valves, force: ft.force, theta: angle.theta, sensor: ft.wrench, monitor: mfac.u,
             reset: false}
  wrist:   {type: plant.wrist, params: {env: none}, inputs: {valves: sup.valves}}
log: {signals: [plan.theta, angle.theta, wrist.theta, ft.force, judge.contact, imp.x_r, ik.theta, mfac.u,
                mfac.phi, sup.tripped, sup.reason, wrist.pressure]}
