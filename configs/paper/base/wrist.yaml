# Base of every paper case on the simulated pneumatic wrist: the full loop of
# configs/control/wrist_base.yaml (the cascade inner loop: pneumatic.angle → pneumatic.pressure
# on the 10 ms valves, 13-bit angle sensor, F/T sensor with 1 % gain error, pressure
# transducers, safety supervisor at 30 N that exhausts the muscles when tripped). Cases
# include this, one file of ctrl/, and set F_r (imp.force_ref) and wrist.env.
include: [../../control/wrist_base.yaml]
duration: 30s
blocks:
  imp: {inputs: {force_ref: 0}}
log: {signals: [plan.theta, wrist.theta, wrist.force, ft.force, wrist.in_contact, wrist.x_env, judge.contact,
                imp, ang.torque, preg.switches, wrist.air, sup.tripped, sup.reason]}
# The signals `pneuma reproduce` reads (tools/reproduce/cases.cpp); ctrl/ha_*.yaml add alpha.
roles: {force: imp.force, force_ref: imp.force_ref, in_contact: wrist.in_contact, plan_theta: "plan.theta[1]",
        env_position: wrist.x_env, tripped: sup.tripped, trip_reason: sup.reason}
