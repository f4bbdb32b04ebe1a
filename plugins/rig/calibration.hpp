// From the firmware's 10-bit ADC counts to SI: v_i = adc_i · vref / 1024 (V);
//   wrench = C (v_0..5 − v0_0..5)   C: 6×6, row-major, N/V and N·m/V (the F/T sensor's
//                                    calibration matrix from its data sheet or a fit)
//   theta_j = g_j (v_{6+j} − v0_{6+j})  g_j rad/V (the angle sensors on ADC6, ADC7)
#pragma once

#include <array>
#include <cstdint>

#include "rig_protocol.h"

namespace pneuma::rig {

struct Calibration {
  double vref_v = 5.0;
  std::array<double, 36> ft_matrix{};  ///< row-major; default identity (set in the block)
  std::array<double, 6> ft_zero_v{};
  std::array<double, 2> theta_gain{};
  std::array<double, 2> theta_zero_v{};

  void apply(const std::uint16_t (&adc)[RIG_ADC_CHANNELS], double (&volts)[RIG_ADC_CHANNELS], double (&wrench)[6],
             double (&theta)[2]) const noexcept;
};

}  // namespace pneuma::rig
