# Paper Fig. 4: F_r = 0 N, fixed environment at (15, 0, 98.87) mm, K_e = 10 N/mm;
# on the pneumatic wrist with the paper's PSA-MFAC inner loop, conventional impedance (K_d = 10 N/mm).
include: [base/wrist_mfac.yaml, ctrl/conventional.yaml]
blocks:
  imp: {inputs: {force_ref: 0}}
  wrist: {params: {env: paper_fixed}}
