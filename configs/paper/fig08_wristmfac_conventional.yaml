# Paper Fig. 8: F_r = 10 N, fixed environment (the caption repeats Fig. 7; DESIGN.md §4.12);
# on the pneumatic wrist with the paper's PSA-MFAC inner loop, conventional impedance (K_d = 10 N/mm).
include: [base/wrist_mfac.yaml, ctrl/conventional.yaml]
blocks:
  imp: {inputs: {force_ref: 10}}
  wrist: {params: {env: paper_fixed}}
