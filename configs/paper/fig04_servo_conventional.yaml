# Paper Fig. 4: F_r = 0 N, fixed environment at (15, 0, 98.87) mm, K_e = 10 N/mm;
# on the ideal position servo, conventional impedance (K_d = 10 N/mm).
include: [base/servo.yaml, ctrl/conventional.yaml]
blocks:
  imp: {inputs: {force_ref: 0}}
  servo: {params: {env: paper_fixed}}
