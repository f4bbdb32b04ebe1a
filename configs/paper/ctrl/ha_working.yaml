# Hammerstein adaptive controller, working reading (DESIGN.md §4.3–4.6): the fast linear
# element K' = 10 N/mm, C' = 0.06 N·s/mm, M' = 1e-4 N·s²/mm (in mm and N), α0 = [0, 0, 1, 0],
# Γ of eq. 26 times 1e6 (x_st and P scale with M', so eq. 26's Γ alone barely moves α),
# normalised adaptive step, monotone static map, α frozen outside contact; latched judger.
blocks:
  imp:
    type: impedance.hammerstein
    params: {mode: working, length_unit: mm, K_d: 10N/mm, C_d: 0.06N*s/mm, M_d: 1e-4N*s^2/mm,
             alpha0: [0, 0, 1, 0], gamma_rule: eq26, gamma_scale: 1e6, outside: freeze}
