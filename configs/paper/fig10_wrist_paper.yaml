# Paper Fig. 10: F_r = 0 N, eq. 27 environment (cubic, K_e(t) = 15 sin(πt/10) + 15 N/mm³), fixed;
# on the pneumatic wrist, HA controller as printed (mode: paper).
include: [base/wrist.yaml, ctrl/ha_paper.yaml]
blocks:
  imp: {inputs: {force_ref: 0}}
  wrist: {params: {env: paper_eq27_fixed}}
