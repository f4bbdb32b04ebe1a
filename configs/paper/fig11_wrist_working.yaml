# Paper Fig. 11: F_r = 0 N, eq. 27 environment (cubic, K_e(t) = 15 sin(πt/10) + 15 N/mm³), moving;
# on the pneumatic wrist, HA controller, working reading.
include: [base/wrist.yaml, ctrl/ha_working_wrist.yaml]
blocks:
  imp: {inputs: {force_ref: 0}}
  wrist: {params: {env: paper_eq27_moving}}
