# Base of every paper case on the ideal position servo (no pneumatics): the loop of
# configs/control/servo_conventional.yaml (trajectory → forward kinematics → latched
# judger → impedance → inverse kinematics → plant.servo, 20 ms first-order lag, exact
# force sensing), plus a safety supervisor used as a monitor only (its valve output drives
# nothing: `sup.tripped` says whether the 30 N limit of the wrist graphs was crossed).
# Cases include this, one file of ctrl/, and set F_r (imp.force_ref) and servo.env.
include: [../../control/servo_conventional.yaml]
duration: 30s
blocks:
  imp: {inputs: {force_ref: 0}}
  sup:
    type: safety.supervisor
    params: {force_limit: 30N, theta_min: [-35deg, -35deg], theta_max: [35deg, 35deg]}
    inputs: {valves: [false, false, false, false, false, false, false, false], force: servo.force,
             theta: servo.theta, sensor: servo.wrench, monitor: imp.x_r, reset: false}
log: {signals: [plan.theta, servo.theta, servo.force, servo.in_contact, servo.x_env, judge.contact, imp,
                sup.tripped]}
# The signals `pneuma reproduce` reads (tools/reproduce/cases.cpp); ctrl/ha_*.yaml add alpha.
roles: {force: imp.force, force_ref: imp.force_ref, in_contact: servo.in_contact, plan_theta: "plan.theta[1]",
        env_position: servo.x_env, tripped: sup.tripped, trip_reason: sup.reason}
