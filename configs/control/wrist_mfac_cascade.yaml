# PSA-MFAC (eq. 23–25, the paper's law unchanged) over the cascade's pressure loop: its u
# per axis becomes a differential pressure reference (pneumatic.differential) that
# pneumatic.pressure realises within a few valve delays, so the plant MFAC sees, u → θ
# through the pair's stiffness, is fast and does not integrate (compare wrist_mfac.yaml,
# where u is a complementary PWM duty and the chambers integrate it).
include: [wrist_base.yaml]
blocks:
  ang: null
  mfac:
    type: mfac.psa
    # ρ φ̂/(λ + φ̂²) ≈ 5e-4 per tick and degree: an integral loop of about 10 rad/s on a plant
    # whose static gain is ~25°/u (the paper's ρ = λ = 0.1 give 0.5, a thousand times that).
    params: {mode: working, y_unit: deg, eta: 1, mu: 1, rho: 0.005, lambda: 10, rho_min: 0.001, ve: 1, phi0: 1,
             u_min: -1, u_max: 1, adapt_gain: 1e-6}
    inputs: {theta_ref: ik.theta, theta: angle.theta}
  diff: {type: pneumatic.differential, params: {p_mean: 2.5bar, span: 1.5bar}, inputs: {command: mfac.u}}
  preg: {inputs: {p_ref: diff.p_ref}}
  sup: {inputs: {monitor: mfac.u}}
log: {signals: [plan.theta, angle.theta, wrist.theta, ft.force, judge.contact, imp.x_r, ik.theta, mfac.u, mfac.phi,
                diff.p_ref, psens.pressure, preg.switches, sup.tripped, sup.reason, wrist.pressure, wrist.air]}
