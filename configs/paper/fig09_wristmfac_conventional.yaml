# Paper Fig. 9: F_r = 10 N, moving environment X_b = 10 sin(πt/10) + 20 mm, K_e = 10 N/mm;
# on the pneumatic wrist with the paper's PSA-MFAC inner loop, conventional impedance (K_d = 10 N/mm).
include: [base/wrist_mfac.yaml, ctrl/conventional.yaml]
blocks:
  imp: {inputs: {force_ref: 10}}
  wrist: {params: {env: paper_moving}}
