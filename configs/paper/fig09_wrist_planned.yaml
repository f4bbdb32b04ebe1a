# Paper Fig. 9: F_r = 10 N, moving environment X_b = 10 sin(πt/10) + 20 mm, K_e = 10 N/mm;
# on the pneumatic wrist, conventional impedance (K_d = 10 N/mm), eq. 7 as x_r = x_p − Δx'.
include: [base/wrist.yaml, ctrl/conventional_planned.yaml]
blocks:
  imp: {inputs: {force_ref: 10}}
  wrist: {params: {env: paper_moving}}
