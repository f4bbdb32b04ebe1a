# Paper Fig. 16 (experiment, F_r = 5 N), contact object: rubber ball (hand-held);
# on the pneumatic wrist with the paper's PSA-MFAC inner loop, HA controller, working reading.
include: [base/wrist_mfac_experiment.yaml, ctrl/ha_working.yaml]
blocks:
  imp: {inputs: {force_ref: 5}}
  wrist: {params: {env: rubber_ball}}
