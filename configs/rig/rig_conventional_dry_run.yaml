# Dry run of rig_conventional.yaml on the emulated firmware (constant 2.5 V analog inputs:
# the plumbing, timing and safety paths are exercised, not the control performance).
#   pneuma run configs/rig/rig_conventional_dry_run.yaml --pace
include: [rig_conventional.yaml]
duration: 4s
blocks:
  rig:
    type: rig.serial
    params: {port: simavr, command: valves, watchdog: 50ms, timeout: 10ms}
    inputs: {valves: sup.valves}
