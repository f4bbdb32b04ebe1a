#include "calibration.hpp"

namespace pneuma::rig {

void Calibration::apply(const std::uint16_t (&adc)[RIG_ADC_CHANNELS], double (&volts)[RIG_ADC_CHANNELS],
                        double (&wrench)[6], double (&theta)[2]) const noexcept {
  for (unsigned i = 0; i < RIG_ADC_CHANNELS; ++i) volts[i] = adc[i] * vref_v / 1024.0;
  for (int r = 0; r < 6; ++r) {
    double s = 0.0;
    for (int k = 0; k < 6; ++k) s += ft_matrix[6 * r + k] * (volts[k] - ft_zero_v[k]);
    wrench[r] = s;
  }
  for (int j = 0; j < 2; ++j) theta[j] = theta_gain[j] * (volts[6 + j] - theta_zero_v[j]);
}

}  // namespace pneuma::rig
