#include "rig/calibration.hpp"

#include <cmath>
#include <limits>

namespace pneuma::rig {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

double PressureCalibration::pressure_pa(unsigned k, double v) const noexcept {
  if (!(v >= v_min && v <= v_max)) return kNaN;
  return range_pa * (v - v_zero[k]) / (v_full[k] - v_zero[k]);
}

double PressureCalibration::volts_at(unsigned k, double pa) const noexcept {
  return v_zero[k] + (v_full[k] - v_zero[k]) * pa / range_pa;
}

void Calibration::apply(const rig_status& st, Reading& out) const noexcept {
  const unsigned measured = st.version >= 2 ? RIG_ADC_CHANNELS : RIG_ADC_CHANNELS_V1;
  for (unsigned i = 0; i < RIG_ADC_CHANNELS; ++i) out.volts[i] = i < measured ? st.adc[i] * vref_v / 1024.0 : kNaN;
  for (int r = 0; r < 6; ++r) {
    double s = 0.0;
    for (int k = 0; k < 6; ++k) s += ft_matrix[6 * r + k] * (out.volts[k] - ft_zero_v[k]);
    out.wrench[r] = s;
  }
  for (int j = 0; j < 2; ++j) out.theta[j] = theta_gain[j] * (out.volts[6 + j] - theta_zero_v[j]);
  out.pressure_ok = measured == RIG_ADC_CHANNELS;
  for (unsigned k = 0; k < RIG_PRESSURES; ++k) {
    out.pressure_pa[k] = pressure.pressure_pa(k, out.volts[RIG_ADC_PRESSURE + k]);  // NaN volts: NaN
    out.pressure_ok = out.pressure_ok && !std::isnan(out.pressure_pa[k]);
  }
}

}  // namespace pneuma::rig
