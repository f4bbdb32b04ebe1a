# The full closed loop on the simulated pneumatic wrist with the cascade inner loop:
#   trajectory → forward kinematics → judger → impedance → inverse kinematics (eq. 22)
#   → pneumatic.angle (θ_r → 4 pressure references: feedforward through the inverse static
#     muscle model + PID, contact-scheduled gains)
#   → pneumatic.pressure (per muscle: fill / hold / vent with delay prediction)
#   → safety supervisor → plant → angle sensor (13 bit), F/T sensor, pressure transducers
#   → back to kinematics, judger, impedance, the angle and the pressure loops.
# Conventional impedance (K_d = 10 N/mm), no environment (free space); the other wrist
# graphs include this file and override what differs. wrist_mfac.yaml is the paper's
# inner loop (PSA-MFAC on complementary PWM), wrist_mfac_cascade.yaml PSA-MFAC over the
# pressure loop.
tick: 1ms
duration: 12s
seed: 1
blocks:
  plan:    {type: trajectory.joint, params: {shape: sine, amplitude: 20deg, frequency: 0.08333333333333333Hz}}
  fk_plan: {type: kinematics.forward, inputs: {theta: plan.theta}}
  angle:   {type: sensors.angle, inputs: {theta: wrist.theta}}
  ft:      {type: sensors.ft, inputs: {wrench: wrist.wrench}}
  psens:   {type: sensors.pressure, inputs: {pressure: wrist.pressure}}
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
  ang:
    type: pneumatic.angle
    # contact gains: the force loop's crossover is ki_contact / (K_d R²) = 10 rad/s
    params: {kp: 15, ki: 60, kd: 0.05, kp_contact: 8, ki_contact: 1000, kd_contact: 0.05, p_mean: 2bar, p_max: 3.3bar}
    inputs: {theta_ref: ik.theta, theta: angle.theta, contact: judge.contact}
  preg:
    type: pneumatic.pressure
    # in contact a narrower band: 2.5 kPa would be a force error of ±0.4 N on the fixed object
    params: {valve_delay: 10ms, min_pulse: 3ms, deadband: 2.5kPa, deadband_contact: 0.5kPa}
    inputs: {p_ref: ang.p_ref, p: psens.pressure, contact: judge.contact}
  sup:
    type: safety.supervisor
    params: {force_limit: 30N, theta_min: [-35deg, -35deg], theta_max: [35deg, 35deg], safe_state: exhaust}
    inputs: {valves: preg.valves, force: ft.force, theta: angle.theta, sensor: ft.wrench, monitor: ang.torque,
             reset: false}
  wrist:   {type: plant.wrist, params: {env: none}, inputs: {valves: sup.valves}}
log: {signals: [plan.theta, angle.theta, wrist.theta, ft.force, judge.contact, imp.x_r, ik.theta, ang.p_ref,
                ang.torque, psens.pressure, preg.switches, sup.tripped, sup.reason, wrist.pressure, wrist.air]}
