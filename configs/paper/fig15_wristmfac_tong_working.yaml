# Paper Fig. 15 (experiment, F_r = 3 N), contact object: tong (hand-held);
# on the pneumatic wrist with the paper's PSA-MFAC inner loop, HA controller, working reading.
include: [base/wrist_mfac_experiment.yaml, ctrl/ha_working.yaml]
blocks:
  imp: {inputs: {force_ref: 3}}
  wrist: {params: {env: tong}}
