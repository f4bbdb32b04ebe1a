# Paper Fig. 15 (experiment, F_r = 3 N), contact object: plastic box (hand-held);
# on the pneumatic wrist, HA controller, working reading.
include: [base/wrist_experiment.yaml, ctrl/ha_working_wrist.yaml]
blocks:
  imp: {inputs: {force_ref: 3}}
  wrist: {params: {env: plastic_box}}
