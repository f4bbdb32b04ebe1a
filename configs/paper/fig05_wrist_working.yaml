# Paper Fig. 5: F_r = 0 N, moving environment X_b = 10 sin(πt/10) + 20 mm, K_e = 10 N/mm;
# on the pneumatic wrist, HA controller, working reading.
include: [base/wrist.yaml, ctrl/ha_working_wrist.yaml]
blocks:
  imp: {inputs: {force_ref: 0}}
  wrist: {params: {env: paper_moving}}
