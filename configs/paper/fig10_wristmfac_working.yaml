# Paper Fig. 10: F_r = 0 N, eq. 27 environment (cubic, K_e(t) = 15 sin(πt/10) + 15 N/mm³), fixed;
# on the pneumatic wrist with the paper's PSA-MFAC inner loop, HA controller, working reading.
include: [base/wrist_mfac.yaml, ctrl/ha_working.yaml]
blocks:
  imp: {inputs: {force_ref: 0}}
  wrist: {params: {env: paper_eq27_fixed}}
