# Full closed loop, Hammerstein adaptive impedance (working reading: fast element in mm,
# force-error adaptive law of issue 13, DESIGN.md §4.6), fixed environment, F_r = 3 N.
# The element must be slow against the inner loop's bandwidth g: α2 K_e g < C'K'/M'.
include: [wrist_base.yaml]
blocks:
  imp:
    type: impedance.hammerstein
    params: {mode: working, length_unit: mm, K_d: 10N/mm, C_d: 0.06N*s/mm, M_d: 1e-4N*s^2/mm,
             outside: freeze}
    inputs: {x_p: fk_plan.s, x: fk.s, force: ft.force, force_ref: 3, contact: judge.contact}
  wrist: {type: plant.wrist, params: {env: paper_fixed}, inputs: {valves: sup.valves}}
log: {signals: [plan.theta, angle.theta, ft.force, judge.contact, imp.x_r, imp.alpha, mfac.u, sup.tripped]}
