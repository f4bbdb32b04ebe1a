# Paper Fig. 15 (experiment, F_r = 3 N), contact object: tong (hand-held);
# on the ideal position servo, conventional impedance (K_d = 1.5 N/mm, paper §V).
include: [base/servo_experiment.yaml, ctrl/conventional.yaml]
blocks:
  imp: {params: {K_d: 1.5N/mm}, inputs: {force_ref: 3}}
  servo: {params: {env: tong}}
