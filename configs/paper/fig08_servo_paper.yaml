# Paper Fig. 8: F_r = 10 N, fixed environment (the caption repeats Fig. 7; DESIGN.md §4.12);
# on the ideal position servo, HA controller as printed (mode: paper).
include: [base/servo.yaml, ctrl/ha_paper.yaml]
blocks:
  imp: {inputs: {force_ref: 10}}
  servo: {params: {env: paper_fixed}}
