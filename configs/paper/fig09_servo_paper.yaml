# Paper Fig. 9: F_r = 10 N, moving environment X_b = 10 sin(πt/10) + 20 mm, K_e = 10 N/mm;
# on the ideal position servo, HA controller as printed (mode: paper).
include: [base/servo.yaml, ctrl/ha_paper.yaml]
blocks:
  imp: {inputs: {force_ref: 10}}
  servo: {params: {env: paper_moving}}
