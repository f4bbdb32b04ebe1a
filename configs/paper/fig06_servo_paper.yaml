# Paper Fig. 6: F_r = 3 N, fixed environment at (15, 0, 98.87) mm, K_e = 10 N/mm;
# on the ideal position servo, HA controller as printed (mode: paper).
include: [base/servo.yaml, ctrl/ha_paper.yaml]
blocks:
  imp: {inputs: {force_ref: 3}}
  servo: {params: {env: paper_fixed}}
