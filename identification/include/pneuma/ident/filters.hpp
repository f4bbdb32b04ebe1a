// Signal conditioning for identification: zero-phase low-pass, resampling, and the
// Savitzky–Golay smoothing differentiator (local cubic least squares over an odd window).
#pragma once

#include <span>
#include <vector>

namespace pneuma::ident {

/// 2nd-order Butterworth low-pass (bilinear, pre-warped) run forward then backward, with
/// the ends padded by odd reflection; cutoff below Nyquist.
std::vector<double> lowpass_zero_phase(std::span<const double> x, double dt_s, double cutoff_hz);

/// y(t_new) by linear interpolation of (t, y); t strictly increasing, t_new inside it.
std::vector<double> interpolate(std::span<const double> t, std::span<const double> y, std::span<const double> t_new);

/// Coefficients h (length `window`, odd, ≥ 5) of the order-`deriv` derivative of a local
/// cubic fit at the window centre, for unit sample period: d^k y/dt^k ≈ Σ h_j y_{i+j−w/2} / dt^k.
std::vector<double> savgol_coefficients(int window, int deriv);

/// The `deriv`-th derivative (0 = smoothed value) of y sampled at dt; the first and last
/// window/2 samples use the nearest full window's coefficients shifted (valid but noisier).
std::vector<double> savgol(std::span<const double> y, double dt_s, int window, int deriv);

}  // namespace pneuma::ident
