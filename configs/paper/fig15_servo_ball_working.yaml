# Paper Fig. 15 (experiment, F_r = 3 N), contact object: rubber ball (hand-held);
# on the ideal position servo, HA controller, working reading.
include: [base/servo_experiment.yaml, ctrl/ha_working.yaml]
blocks:
  imp: {inputs: {force_ref: 3}}
  servo: {params: {env: rubber_ball}}
