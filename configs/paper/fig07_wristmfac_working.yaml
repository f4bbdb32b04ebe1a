# Paper Fig. 7: F_r = 3 N, moving environment X_b = 10 sin(πt/10) + 20 mm, K_e = 10 N/mm;
# on the pneumatic wrist with the paper's PSA-MFAC inner loop, HA controller, working reading.
include: [base/wrist_mfac.yaml, ctrl/ha_working.yaml]
blocks:
  imp: {inputs: {force_ref: 3}}
  wrist: {params: {env: paper_moving}}
