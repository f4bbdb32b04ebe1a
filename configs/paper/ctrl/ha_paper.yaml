# Hammerstein adaptive controller exactly as printed (mode: paper): K' = C' = M' = 1 in mm
# and N, α0 = [0, 0, 1, 0], Γ of eq. 26, eq. 20 and the projection of eq. 21 on every tick,
# and the paper's F ≠ 0 contact judger. DESIGN.md §4.6: at K_e = 10 N/mm the linearised
# loop M's³ + C's² + K's + α2 K_e g is unstable unless α2 K_e g < C'K'/M' = 1 /s.
blocks:
  judge: {params: {mode: paper}}
  imp:
    type: impedance.hammerstein
    params: {mode: paper, length_unit: mm, K_d: 1N/mm, C_d: 1N*s/mm, M_d: 1N*s^2/mm,
             alpha0: [0, 0, 1, 0], gamma_rule: eq26, gamma_scale: 1}
roles: {alpha: imp.alpha}  # [α4, α3, α2, α1] in the reproduction's data and REPORT.md
