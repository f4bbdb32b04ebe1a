// Gauge pressure transducer, one per muscle (the usual rig change for PAM control: a
// 0–10 bar gauge transducer with a ratiometric 0.5–4.5 V output on the Mega2560's 10-bit
// ADC, whence the default resolution of 10 bar / (4/5 · 1024) = 12.2 mbar).
//   y(k) = y(k−1) + a (p_abs(k) − p_atm − y(k−1)),  a = 1 − exp(−T/τ)   (first-order lag,
//          the exact discretisation of τ ẏ + y = p_g at the sample period T; τ = 0: a = 1)
//   p_m  = clamp(Δ round((y + offset + σ n) / Δ), 0, range)          (Δ = resolution)
// y starts at the first sample (no start-up transient); n is seeded standard normal noise.
// Pa throughout; the output is gauge (what the transducer reads), the input absolute
// (what the plant integrates).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "pneuma/random.hpp"

namespace pneuma::sensors {

struct PressureParams {
  double range_pa = 10e5;          ///< full scale, gauge
  double resolution_pa = 10e5 / 819.2;
  double noise_std_pa = 0.0;
  double lag_s = 0.0;              ///< τ
  std::array<double, 4> offset_pa{};
  double atmosphere_pa = 101325.0;
};

class PressureSensor {
 public:
  void configure(const PressureParams& p, double period_s, std::uint64_t seed) {
    p_ = p;
    a_ = p.lag_s > 0.0 ? -std::expm1(-period_s / p.lag_s) : 1.0;
    seed_ = seed;
    reset();
  }
  void reset() {
    rng_.reseed(seed_);
    started_ = false;
  }
  std::array<double, 4> measure(const std::array<double, 4>& p_abs) {
    std::array<double, 4> out{};
    for (int i = 0; i < 4; ++i) {
      const double g = p_abs[i] - p_.atmosphere_pa;
      y_[i] = started_ ? y_[i] + a_ * (g - y_[i]) : g;
      double x = y_[i] + p_.offset_pa[i];
      if (p_.noise_std_pa > 0.0) x += p_.noise_std_pa * rng_.normal();
      if (p_.resolution_pa > 0.0) x = p_.resolution_pa * std::nearbyint(x / p_.resolution_pa);
      out[i] = std::clamp(x, 0.0, p_.range_pa);
    }
    started_ = true;
    return out;
  }

 private:
  PressureParams p_;
  double a_ = 1.0;
  std::uint64_t seed_ = 0;
  Rng rng_;
  std::array<double, 4> y_{};
  bool started_ = false;
};

}  // namespace pneuma::sensors
