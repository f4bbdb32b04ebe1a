#include "mfac/psa_mfac.hpp"

#include <algorithm>
#include <cmath>

namespace pneuma::mfac {

void PsaMfac::reset() noexcept {
  s_.fill(0.0);
  s_[kPhi] = p_.phi0;
  s_[kEta] = p_.eta;
  s_[kRho] = p_.rho;
  s_[kMu] = p_.mu;
  s_[kLambda] = p_.lambda;
  s_[kVe] = p_.ve;
}

double PsaMfac::step(double y_ref, double y) noexcept {
  double& phi = s_[kPhi];
  double& u = s_[kU];
  double& du = s_[kDu];
  double& eta = s_[kEta];
  double& rho = s_[kRho];
  double& mu = s_[kMu];
  double& lambda = s_[kLambda];
  double& ve = s_[kVe];

  const double er = y_ref - y;
  if (s_[kStarted] == 0.0) {  // no Δy and no Δer on the first tick
    s_[kYPrev] = y;
    s_[kErPrev] = er;
    s_[kStarted] = 1.0;
  }
  const double dy = y - s_[kYPrev];

  // eq. (23) and the reset
  phi += eta * du / (mu + du * du) * (dy - phi * du);
  if (std::fabs(phi) <= p_.epsilon || std::fabs(du) <= p_.epsilon ||
      std::signbit(phi) != std::signbit(p_.phi0))
    phi = p_.phi0;

  // eq. (24), limited: the stored u is the applied one (anti-windup)
  const double u_prev = u;
  u = std::clamp(u_prev + rho * phi / (lambda + phi * phi) * er, p_.u_min, p_.u_max);
  du = u - u_prev;

  // eq. (25)
  const double g = std::fabs((er - s_[kErPrev]) / p_.period_s * er);
  const double ve_k = ve;
  if (p_.mode == Mode::paper) {
    eta -= g;
    rho += g;
    ve -= g;
    mu -= ve_k * er;
    lambda += ve * er;
  } else if (p_.adapt_gain > 0.0) {
    const double a = p_.adapt_gain;
    ve = std::clamp(ve - a * g, -p_.ve_max, p_.ve_max);
    eta = std::clamp(eta - a * g, p_.eta_min, 1.0);
    rho = std::clamp(rho + a * g, p_.rho_min, 1.0);
    mu = std::clamp(mu - a * ve_k * er, p_.mu_min, p_.mu_max);
    lambda = std::clamp(lambda + a * ve * er, p_.lambda_min, p_.lambda_max);
  }
  s_[kYPrev] = y;
  s_[kErPrev] = er;
  return u;
}

}  // namespace pneuma::mfac
