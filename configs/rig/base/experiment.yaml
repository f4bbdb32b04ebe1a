# Paper §V (Figs. 14–16) on the REAL rig, without its impedance controller (a fragment:
# rig_experiment_conventional.yaml and rig_experiment_ha.yaml include it and add `imp`): the
# experiment's 4 s square wave between 0° and 30° (configs/paper/base/wrist_experiment.yaml)
# against the hand-held object, the cascade inner loop of configs/control/wrist_base.yaml
# (its contact gains; the conventional controller's file sets those of K_d = 1.5 N/mm, as
# the simulated cases do), the four pressure transducers, valves out through rig.serial.
# hil_experiment_*.yaml change the port.
# Calibration, for the front ends of docs/hil.md (set yours):
#   F/T: the ATI's ±5 V (±165 N Fx, Fy, ±495 N Fz, ±15 N·m) through a 2:1 level shifter,
#        2.5 V at zero: ft_matrix = 2 · range / 5 V = 66, 66, 198, 6, 6, 6 per V; ft_zero the
#        tared volts at rest (here 511 counts = 2.49512 V)
#   angles: an analog output over ±45° on ADC6/7: theta_gain = (π/2) / 5 V; theta_zero tared
tick: 1ms
duration: 20s
seed: 1
blocks:
  plan:    {type: trajectory.joint, params: {shape: square, amplitude: 15deg, offset: 15deg, frequency: 0.25Hz, duty: 0.5}}
  fk_plan: {type: kinematics.forward, inputs: {theta: plan.theta}}
  ft:      {type: sensors.ft, params: {accuracy: 0}, inputs: {wrench: rig.wrench}}
  fk:      {type: kinematics.forward, inputs: {theta: rig.theta}}
  judge:
    type: impedance.judger
    params: {mode: working, enter: 0.3N}
    inputs: {force: ft.force, x_p: fk_plan.s, x: fk.s, x_r: imp.x_r}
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
    params: {port: /dev/ttyACM0, command: valves, watchdog: 50ms, timeout: 10ms, pressures: true,
             ft_matrix: [66, 0, 0, 0, 0, 0,  0, 66, 0, 0, 0, 0,  0, 0, 198, 0, 0, 0,
                         0, 0, 0, 6, 0, 0,  0, 0, 0, 0, 6, 0,  0, 0, 0, 0, 0, 6],
             ft_zero: [2.49512, 2.49512, 2.49512, 2.49512, 2.49512, 2.49512],
             theta_gain: [0.3141592653589793, 0.3141592653589793], theta_zero: [2.49512, 2.49512]}
    inputs: {valves: sup.valves}
log: {signals: [plan.theta, rig.theta, ft.force, judge.contact, imp.x_r, ang.p_ref, rig.pressure, preg.switches,
                sup.tripped, sup.reason, rig.link_ok, rig.age, rig.errors, rig.lost, rig.rtt, rig.applied]}
