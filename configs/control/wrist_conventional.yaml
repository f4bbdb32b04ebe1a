# Full closed loop on the cascade, conventional impedance (K_d = 10 N/mm), the paper's
# fixed environment (K_e = 10 N/mm at (15, 0, 98.87) mm), F_r = 3 N.
include: [wrist_base.yaml]
blocks:
  wrist: {params: {env: paper_fixed}}
log: {signals: [plan.theta, angle.theta, ft.force, judge.contact, imp.x_r, ang.p_ref, psens.pressure,
                preg.switches, sup.tripped, sup.reason, wrist.in_contact, wrist.x_env, wrist.air]}
