# The conventional impedance loop of configs/control/servo_conventional.yaml against the
# environment that `pneuma identify` fitted to a log of servo_excite.yaml:
#   pneuma run configs/ident/servo_excite.yaml --log excite.csv
#   pneuma identify linear excite.csv --x 'enc.theta[1]' --x-scale 0.1 --lever 0.1 --fix M_e=0 --out out
#   cp out/identified.yaml configs/ident/
# identified.yaml (written by that command, unedited) overrides the servo's env_* params:
# K_e = 9.999 N/mm, C_e = 0.0498 N·s/mm, x_e = 17.452 mm (true 10, 0.05, 17.453).
#   pneuma run configs/ident/servo_identified.yaml --log loop.csv
include: [../control/servo_conventional.yaml, identified.yaml]
