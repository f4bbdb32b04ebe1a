# Paper Fig. 11: F_r = 0 N, eq. 27 environment (cubic, K_e(t) = 15 sin(πt/10) + 15 N/mm³), moving;
# on the ideal position servo, conventional impedance (K_d = 10 N/mm), eq. 7 as x_r = x_p − Δx'.
include: [base/servo.yaml, ctrl/conventional_planned.yaml]
blocks:
  imp: {inputs: {force_ref: 0}}
  servo: {params: {env: paper_eq27_moving}}
