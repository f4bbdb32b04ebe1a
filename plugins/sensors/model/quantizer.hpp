// Uniform quantizer of an absolute angle sensor (paper §V: CJMCU-99, 13-bit).
//   Δ = (hi − lo) / 2^bits,  code = clamp(round((θ + n − lo)/Δ), 0, 2^bits − 1),  θ_q = lo + code·Δ
// Rounding to the nearest code puts a code on lo + kΔ: with lo = −π, 0 is exact.
// n is optional Gaussian noise of std σ (seeded, added before quantization).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace pneuma::sensors {

struct Quantizer {
  double lo = -3.141592653589793, step = 2.0 * 3.141592653589793 / 8192.0;
  double max_code = 8191.0;

  static Quantizer make(double lo, double hi, int bits) {
    Quantizer q;
    const double codes = std::ldexp(1.0, bits);
    q.lo = lo;
    q.step = (hi - lo) / codes;
    q.max_code = codes - 1.0;
    return q;
  }
  double operator()(double x) const {
    const double code = std::clamp(std::nearbyint((x - lo) / step), 0.0, max_code);
    return lo + code * step;
  }
};

}  // namespace pneuma::sensors
