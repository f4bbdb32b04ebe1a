# Full closed loop on the cascade, Hammerstein adaptive impedance (working reading: fast
# element in mm, normalised adaptive step, monotone map, DESIGN.md §4.6), the paper's fixed
# environment (K_e = 10 N/mm at (15, 0, 98.87) mm), F_r = 3 N.
include: [wrist_base.yaml]
blocks:
  imp:
    type: impedance.hammerstein
    params: {mode: working, length_unit: mm, K_d: 10N/mm, C_d: 0.06N*s/mm, M_d: 1e-4N*s^2/mm,
             gamma_rule: eq26, gamma_scale: 1e6, outside: freeze}
  wrist: {params: {env: paper_fixed}}
log: {signals: [plan.theta, angle.theta, ft.force, judge.contact, imp.x_r, imp.alpha, ang.p_ref, psens.pressure,
                preg.switches, sup.tripped, sup.reason, wrist.in_contact, wrist.x_env, wrist.air]}
