# Paper Fig. 11: F_r = 0 N, eq. 27 environment (cubic, K_e(t) = 15 sin(πt/10) + 15 N/mm³), moving;
# on the ideal position servo, HA controller as printed (mode: paper).
include: [base/servo.yaml, ctrl/ha_paper.yaml]
blocks:
  imp: {inputs: {force_ref: 0}}
  servo: {params: {env: paper_eq27_moving}}
