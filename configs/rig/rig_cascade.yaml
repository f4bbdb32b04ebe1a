# The closed loop on the REAL rig with the cascade inner loop (configs/control/wrist_base.yaml):
# conventional impedance (K_d = 10 N/mm, F_r = 3 N), pneumatic.angle → pneumatic.pressure on
# the four muscle pressure transducers (rig protocol version 2, ADC8..11: flash the
# version-2 firmware, docs/RIG_PROTOCOL.md), valves out through rig.serial. Calibrate
# theta_gain/theta_zero, ft_matrix/ft_zero and pressure_v_zero/pressure_v_full for your
# sensors, and set the controllers' muscle and valve models to your rig's.
#   pneuma run configs/rig/rig_cascade.yaml --realtime
tick: 1ms
duration: 12s
seed: 1
blocks:
  plan:    {type: trajectory.joint, params: {shape: sine, amplitude: 20deg, frequency: 0.08333333333333333Hz}}
  fk_plan: {type: kinematics.forward, inputs: {theta: plan.theta}}
  ft:      {type: sensors.ft, params: {accuracy: 0}, inputs: {wrench: rig.wrench}}
  fk:      {type: kinematics.forward, inputs: {theta: rig.theta}}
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
    params: {kp: 15, ki: 60, kd: 0.05, kp_contact: 8, ki_contact: 1000, kd_contact: 0.05, p_mean: 2bar, p_max: 3.3bar}
    inputs: {theta_ref: ik.theta, theta: rig.theta, contact: judge.contact}
  preg:
    type: pneumatic.pressure
    # the free-space band in contact too: the pressure transducers' count is 1.22 kPa
    # (docs/hil.md), below which a band would hunt
    params: {valve_delay: 10ms, min_pulse: 3ms, deadband: 2.5kPa}
    inputs: {p_ref: ang.p_ref, p: rig.pressure, contact: judge.contact}
  sup:
    type: safety.supervisor
    params: {force_limit: 30N, theta_min: [-35deg, -35deg], theta_max: [35deg, 35deg], safe_state: exhaust,
             stale_ticks: 20, sensor_size: 1}
    inputs: {valves: preg.valves, force: ft.force, theta: rig.theta, sensor: rig.heartbeat, monitor: ang.torque,
             reset: false}
  rig:
    type: rig.serial
    params: {port: /dev/ttyACM0, command: valves, watchdog: 50ms, timeout: 10ms, pressures: true}
    inputs: {valves: sup.valves}
log: {signals: [plan.theta, rig.theta, ft.force, judge.contact, imp.x_r, ang.p_ref, rig.pressure, preg.switches,
                sup.tripped, sup.reason, rig.link_ok, rig.age, rig.errors, rig.lost, rig.rtt]}
