# Paper Fig. 14 (experiment, F_r = 1 N), contact object: rubber ball (hand-held);
# on the pneumatic wrist, conventional impedance (K_d = 1.5 N/mm, paper §V).
include: [base/wrist_experiment.yaml, ctrl/conventional.yaml]
blocks:
  # the inner loop's contact gains scale with K_d: the force loop's crossover stays
  # ki_contact / (K_d R²) = 10 rad/s (configs/control/wrist_base.yaml)
  ang: {params: {kp_contact: 1.2, ki_contact: 150}}
  imp: {params: {K_d: 1.5N/mm}, inputs: {force_ref: 1}}
  wrist: {params: {env: rubber_ball}}
