# The paper's θ_Y = π/9 sin(πt/6) in free space on the pneumatic wrist with PSA-MFAC
# (the full chain of wrist_base.yaml, no environment): the RMS angle tracking error is
# tests/control/test_graph_wrist.cpp's measure.
include: [wrist_base.yaml]
