// From the firmware's 10-bit ADC counts to SI: v_i = adc_i · vref / 1024 (V);
//   wrench = C (v_0..5 − v0_0..5)   C: 6×6, row-major, N/V and N·m/V (the F/T sensor's
//                                    calibration matrix from its data sheet or a fit)
//   theta_j = g_j (v_{6+j} − v0_{6+j})  g_j rad/V (the angle sensors on ADC6, ADC7)
//   p_k = range · (v_{8+k} − vz_k) / (vf_k − vz_k)   Pa gauge, muscle m(k+1) on ADC(8+k)
// The pressure transducers are gauge sensors with a ratiometric output (vz at 0 Pa gauge,
// vf at `range`, typically 0.5 V and 4.5 V of a 5 V supply). Supplied from the Arduino's
// 5 V, which is also AVCC, the ADC's reference, their counts do not depend on the exact
// supply voltage: the calibration holds at the nominal 5 V. A pressure is NaN when its
// voltage is outside [v_min, v_max] (an open wire reads 0 V through the input's
// pull-down, a short to the supply 5 V) or when the status is protocol version 1, which
// carries no ADC8..11.
#pragma once

#include <array>
#include <cstdint>

#include "rig_protocol.h"

namespace pneuma::rig {

struct PressureCalibration {
  double range_pa = 10e5;                                        ///< full scale, Pa gauge (10 bar)
  std::array<double, RIG_PRESSURES> v_zero{0.5, 0.5, 0.5, 0.5};  ///< V at 0 Pa gauge
  std::array<double, RIG_PRESSURES> v_full{4.5, 4.5, 4.5, 4.5};  ///< V at range_pa
  double v_min = 0.25, v_max = 4.75;                             ///< outside: a sensor or wiring fault

  /// Pa gauge of transducer k at v volts; NaN outside [v_min, v_max].
  double pressure_pa(unsigned k, double v) const noexcept;
  /// The inverse: the volts transducer k puts out at pa (a model of it, for the emulated rig).
  double volts_at(unsigned k, double pa) const noexcept;
};

struct Calibration {
  double vref_v = 5.0;
  std::array<double, 36> ft_matrix{};  ///< row-major; default identity (set in the block)
  std::array<double, 6> ft_zero_v{};
  std::array<double, 2> theta_gain{};
  std::array<double, 2> theta_zero_v{};
  PressureCalibration pressure;

  struct Reading {
    double volts[RIG_ADC_CHANNELS];  ///< ADC0..11; ADC8..11 NaN in a version-1 status
    double wrench[6];
    double theta[2];
    double pressure_pa[RIG_PRESSURES];  ///< NaN where not measured (see the file comment)
    bool pressure_ok;                   ///< a version-2 status and all four pressures valid
  };

  void apply(const rig_status& st, Reading& out) const noexcept;
};

}  // namespace pneuma::rig
