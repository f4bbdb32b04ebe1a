# Paper Fig. 8: F_r = 10 N, fixed environment (the caption repeats Fig. 7; DESIGN.md §4.12);
# on the pneumatic wrist, HA controller, working reading.
include: [base/wrist.yaml, ctrl/ha_working_wrist.yaml]
blocks:
  imp: {inputs: {force_ref: 10}}
  wrist: {params: {env: paper_fixed}}
