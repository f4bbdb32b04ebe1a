# Paper Fig. 6: F_r = 3 N, fixed environment at (15, 0, 98.87) mm, K_e = 10 N/mm;
# on the pneumatic wrist, HA controller, working reading.
include: [base/wrist.yaml, ctrl/ha_working_wrist.yaml]
blocks:
  imp: {inputs: {force_ref: 3}}
  wrist: {params: {env: paper_fixed}}
