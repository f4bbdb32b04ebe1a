# Paper Fig. 14 (experiment, F_r = 1 N), contact object: tong (hand-held);
# on the pneumatic wrist with the paper's PSA-MFAC inner loop, conventional impedance (K_d = 1.5 N/mm, paper §V).
include: [base/wrist_mfac_experiment.yaml, ctrl/conventional.yaml]
blocks:
  imp: {params: {K_d: 1.5N/mm}, inputs: {force_ref: 1}}
  wrist: {params: {env: tong}}
