# The paper's θ_Y = π/9 sin(πt/6) in free space on the pneumatic wrist with the cascade
# inner loop (wrist_base.yaml, no environment): tests/control/test_graph_wrist.cpp guards
# the tracking error, the valve switching and the air used.
include: [wrist_base.yaml]
