# The working HA of ha_working.yaml on the pneumatic wrist's cascade: α1's rate 3 /s
# instead of 10 /s. The cascade's contact loop already integrates the force error (its
# angle PI, configs/control/wrist_base.yaml), so α1, a second integrator, learns the
# surface's motion more slowly than on the ideal servo, where it is the only one.
include: [ha_working.yaml]
blocks:
  imp: {params: {rates: [0, 0, 30, 3]}}
