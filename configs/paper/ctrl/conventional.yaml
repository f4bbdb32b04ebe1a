# Conventional impedance controller (eq. 3–7), paper §IV: K_d = 10 N/mm, C_d = M_d = 0,
# eq. 7 with the measured position (DESIGN.md §4.1), latched contact judger (§4.2).
# The experiment cases (Figs. 14–16) override K_d with 1.5 N/mm.
blocks:
  imp:
    type: impedance.conventional
    params: {mode: working, law: measured, K_d: 10N/mm, C_d: 0, M_d: 0}
