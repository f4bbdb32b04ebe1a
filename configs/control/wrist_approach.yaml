# The guarded approach: the experiment's square wave θ_Y = π/12 square(πt/2) + π/12 (paper
# §V) onto the hand-held box (wander on), Hammerstein adaptive impedance, F_r = 3 N. The
# plan steps 15° past the object, whose place the controller does not know: x_r moves
# towards it at no more than 20 mm/s until the first contact, then slows only within 5 mm
# of where that contact began (plugins/impedance/approach_guard.hpp, DESIGN.md §7). Without
# the guard (imp.approach_speed=0) the box is hit with about 11 N.
include: [wrist_hammerstein.yaml]
duration: 8s
blocks:
  plan: {params: {shape: square, amplitude: 15deg, offset: 15deg, frequency: 0.25Hz, duty: 0.5}}
  imp: {params: {approach_speed: 20mm/s}}
  wrist: {params: {env: plastic_box}}
