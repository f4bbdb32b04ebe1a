# Paper Fig. 14 (experiment, F_r = 1 N), contact object: rubber ball (hand-held);
# on the pneumatic wrist, HA controller, working reading.
include: [base/wrist_experiment.yaml, ctrl/ha_working_wrist.yaml]
blocks:
  imp: {inputs: {force_ref: 1}}
  wrist: {params: {env: rubber_ball}}
