# The paper's inner loop on the simulated pneumatic wrist, kept as a row of the
# reproduction: configs/control/wrist_mfac.yaml (PSA-MFAC on complementary PWM) with
# everything else as base/wrist.yaml.
include: [../../control/wrist_mfac.yaml]
duration: 30s
blocks:
  imp: {inputs: {force_ref: 0}}
log: {signals: [plan.theta, wrist.theta, wrist.force, ft.force, wrist.in_contact, wrist.x_env, judge.contact,
                imp, mfac.u, pwm.switches, wrist.air, sup.tripped, sup.reason]}
# The signals `pneuma reproduce` reads (tools/reproduce/cases.cpp); ctrl/ha_*.yaml add alpha.
roles: {force: imp.force, force_ref: imp.force_ref, in_contact: wrist.in_contact, plan_theta: "plan.theta[1]",
        env_position: wrist.x_env, tripped: sup.tripped, trip_reason: sup.reason}
