# The paper's inner loop on the simulated pneumatic wrist (DESIGN.md §1, paper Fig. 3):
#   … → inverse kinematics (eq. 22) → PSA-MFAC (eq. 23–25) → antagonist duties
#   → complementary valve PWM (every period fills or vents each muscle) → supervisor → plant.
# Kept as the baseline the cascade (wrist_base.yaml) is measured against: MFAC's
# incremental law on chambers that integrate the duty makes a relay (u at ±1 on most
# ticks, a limit cycle of several degrees near 3 Hz).
# MFAC: one loop per axis, paper §IV initial values (η = μ = ve = 1, ρ = λ = 0.1), law in
# degrees, eq. 25 scaled and bounded (mode working).
include: [wrist_base.yaml]
blocks:
  ang: null
  preg: null
  mfac:
    type: mfac.psa
    params: {mode: working, y_unit: deg, eta: 1, mu: 1, rho: 0.1, lambda: 0.1, ve: 1, phi0: 1,
             u_min: -1, u_max: 1, adapt_gain: 1e-6}
    inputs: {theta_ref: ik.theta, theta: angle.theta}
  anta:    {type: valve_pwm.antagonist, inputs: {command: mfac.u}}
  pwm:     {type: valve_pwm.pwm, inputs: {duty: anta.duty}}
  sup: {inputs: {valves: pwm.valves, monitor: mfac.u}}
log: {signals: [plan.theta, angle.theta, wrist.theta, ft.force, judge.contact, imp.x_r, ik.theta, mfac.u, mfac.phi,
                pwm.switches, sup.tripped, sup.reason, wrist.pressure, wrist.air]}
