# Paper Fig. 15 (experiment, F_r = 3 N), contact object: plastic box (hand-held);
# on the ideal position servo, HA controller as printed (mode: paper).
include: [base/servo_experiment.yaml, ctrl/ha_paper.yaml]
blocks:
  imp: {inputs: {force_ref: 3}}
  servo: {params: {env: plastic_box}}
