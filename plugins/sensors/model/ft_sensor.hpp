// Six-axis force/torque sensor (paper §V: ATI, ±165 N Fx/Fy, ±495 N Fz, accuracy 1 %).
//   w_m,i = sat_i((1 + g_i) w_{i}(k − d) + bias_i + σ_i n_i),   |sat_i(x)| ≤ range_i
//   force = ‖(w_m,0, w_m,1, w_m,2)‖ (what the controllers use),  saturated = any channel clipped
// g_i: a fixed gain error per channel drawn once, uniform in ±accuracy, from the seed;
// n_i: seeded standard normal noise; d: delay in ticks (a fixed ring, no allocation).
#pragma once

#include <array>
#include <cstdint>

#include "pneuma/random.hpp"

namespace pneuma::sensors {

struct FtParams {
  std::array<double, 6> range{165.0, 165.0, 495.0, 15.0, 15.0, 15.0};  ///< N, N·m
  std::array<double, 6> bias{};                                        ///< N, N·m
  double force_noise_std = 0.0, torque_noise_std = 0.0;                ///< N, N·m
  double accuracy = 0.01;                                              ///< gain error bound
  int delay_ticks = 0;
};

struct FtReading {
  std::array<double, 6> wrench{};
  double force = 0.0;
  bool saturated = false;
};

class FtSensor {
 public:
  static constexpr int kMaxDelay = 100;

  void configure(const FtParams& p, std::uint64_t seed);
  void reset();
  /// One tick: the true wrench in, the measurement out.
  FtReading measure(const std::array<double, 6>& wrench);
  const std::array<double, 6>& gains() const { return gain_; }

 private:
  FtParams p_;
  std::uint64_t seed_ = 0;
  Rng rng_;
  std::array<double, 6> gain_{};
  std::array<std::array<double, 6>, kMaxDelay + 1> ring_{};
  int head_ = 0;
};

}  // namespace pneuma::sensors
