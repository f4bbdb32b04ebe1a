// The law of @NAME@.admittance, without the framework (the test links it alone).
//
//   τ_f Δẋ' + Δx' = (F − F_r) / K_d                 force-filtered admittance
//   Δx'(k) = a·Δx'(k−1) + (1 − a)·(F(k) − F_r)/K_d,  a = exp(−T/τ_f)  (exact for an error
//                                                   held over the period T; τ_f = 0: a = 0)
//
// τ_f = 0 is the conventional static law (pneuma's impedance.conventional with
// C_d = M_d = 0, paper eq. 4–6): the filter takes the sensor's noise out of x_r.
#pragma once

#include <cmath>

namespace @NAME@ {

class AdmittanceLaw {
 public:
  /// stiffness_n_per_m > 0, tau_s >= 0, period_s > 0
  AdmittanceLaw(double stiffness_n_per_m, double tau_s, double period_s)
      : inv_k_(1.0 / stiffness_n_per_m), a_(tau_s > 0.0 ? std::exp(-period_s / tau_s) : 0.0) {}

  /// One period: the new Δx' (m) from the last one and the force error F − F_r (N).
  double step(double dx_m, double force_error_n) const noexcept {
    return a_ * dx_m + (1.0 - a_) * force_error_n * inv_k_;
  }
  double pole() const noexcept { return a_; }

 private:
  double inv_k_;
  double a_;
};

}  // namespace @NAME@
