# Paper Fig. 6: F_r = 3 N, fixed environment at (15, 0, 98.87) mm, K_e = 10 N/mm;
# on the pneumatic wrist, conventional impedance (K_d = 10 N/mm), eq. 7 as x_r = x_p − Δx'.
include: [base/wrist.yaml, ctrl/conventional_planned.yaml]
blocks:
  imp: {inputs: {force_ref: 3}}
  wrist: {params: {env: paper_fixed}}
