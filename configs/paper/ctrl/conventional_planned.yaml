# Conventional impedance controller with eq. 7 read as classic position-based impedance,
# x_r = x_p − Δx' (DESIGN.md §4.1's other reading): K_d = 10 N/mm, C_d = M_d = 0. Not an
# integral force law: the steady force is K_e K_d/(K_e + K_d) times the plan's depth past
# the environment plus F_r K_e/(K_e + K_d), not F_r.
include: [conventional.yaml]
blocks:
  imp: {params: {law: planned}}
