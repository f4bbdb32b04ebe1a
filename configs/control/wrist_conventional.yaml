# Full closed loop, conventional impedance, the paper's fixed environment (K_e = 10 N/mm
# at (15, 0, 98.87) mm), F_r = 3 N.
include: [wrist_base.yaml]
blocks:
  wrist: {type: plant.wrist, params: {env: paper_fixed}, inputs: {valves: sup.valves}}
