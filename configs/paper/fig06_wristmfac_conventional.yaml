# Paper Fig. 6: F_r = 3 N, fixed environment at (15, 0, 98.87) mm, K_e = 10 N/mm;
# on the pneumatic wrist with the paper's PSA-MFAC inner loop, conventional impedance (K_d = 10 N/mm).
include: [base/wrist_mfac.yaml, ctrl/conventional.yaml]
blocks:
  imp: {inputs: {force_ref: 3}}
  wrist: {params: {env: paper_fixed}}
