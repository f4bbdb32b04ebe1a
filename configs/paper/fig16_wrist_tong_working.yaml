# Paper Fig. 16 (experiment, F_r = 5 N), contact object: tong (hand-held);
# on the pneumatic wrist, HA controller, working reading.
include: [base/wrist_experiment.yaml, ctrl/ha_working_wrist.yaml]
blocks:
  imp: {inputs: {force_ref: 5}}
  wrist: {params: {env: tong}}
