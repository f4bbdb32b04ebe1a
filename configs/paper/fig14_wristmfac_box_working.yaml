# Paper Fig. 14 (experiment, F_r = 1 N), contact object: plastic box (hand-held);
# on the pneumatic wrist with the paper's PSA-MFAC inner loop, HA controller, working reading.
include: [base/wrist_mfac_experiment.yaml, ctrl/ha_working.yaml]
blocks:
  imp: {inputs: {force_ref: 1}}
  wrist: {params: {env: plastic_box}}
