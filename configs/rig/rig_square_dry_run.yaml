# Dry run of rig_square.yaml: the whole graph against the real firmware ELF emulated
# in-process (simavr, paced to the wall clock) behind a pseudo-terminal, through the same
# serial code as on the rig. The emulator's analog inputs sit at 2.5 V (zero wrench and
# angles with the default calibration).
#   pneuma run configs/rig/rig_square_dry_run.yaml --pace
# (Unpaced, the graph outruns the emulator and the supervisor trips on a stale link:
# that is the check doing its job.)
include: [rig_square.yaml]
duration: 4s
blocks:
  rig:
    type: rig.serial
    params: {port: simavr, command: valves, watchdog: 50ms, timeout: 10ms}
    inputs: {valves: sup.valves}
