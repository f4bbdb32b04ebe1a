# Written by `pneuma identify` (linear model) from /tmp/excite.csv
# fit 98.84 % (estimation), 98.82 % (validation)
#   K_e = 9.99896 ± 0.0018 N/mm
#   C_e = 0.0498431 ± 0.00014 N*s/mm
#   M_e = 0 (fixed) N*s^2/mm
#   x_e = 17.4519 ± 0.00086 mm
# Include it from a graph: include: [THIS_FILE]; the graph's own keys override it.
blocks:
  servo:
    params:
      env_k_linear: 9998.96491N/m
      env_k_cubic: 0N/m^3
      env_damping: 49.843078N*s/m
      env_mass: 0N*s^2/m
      env_geometry: arc
      env_axis: y
      env_position: [0.0173634931, 0, 0.0984810089]  # x_e = R θ_e on the 0.1 m circle
