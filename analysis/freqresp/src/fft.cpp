#include "pneuma/analysis/freqresp/fft.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include <unsupported/Eigen/FFT>

namespace pneuma::analysis {

struct RealDft::Impl {
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> full;
  std::vector<std::complex<double>> time;
};

RealDft::RealDft(std::size_t n) : n_(n), impl_(std::make_unique<Impl>()) {
  if (n == 0) throw std::invalid_argument("RealDft: the transform length must be at least 1");
  impl_->full.resize(n);
}

RealDft::~RealDft() = default;
RealDft::RealDft(RealDft&&) noexcept = default;
RealDft& RealDft::operator=(RealDft&&) noexcept = default;

void RealDft::transform(std::span<const double> x, std::span<std::complex<double>> out) {
  if (x.size() != n_ || out.size() != bins()) {
    throw std::invalid_argument("RealDft: expected " + std::to_string(n_) + " samples and " +
                                std::to_string(bins()) + " output bins, got " + std::to_string(x.size()) +
                                " and " + std::to_string(out.size()));
  }
  // Eigen's FFT (default flags) computes the unscaled forward transform with e^{−j2πkn/N}.
  impl_->fft.fwd(impl_->full.data(), x.data(), static_cast<Eigen::Index>(n_));
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = impl_->full[k];
}

void RealDft::inverse(std::span<const std::complex<double>> half_spectrum, std::span<double> x) {
  if (x.size() != n_ || half_spectrum.size() != bins()) {
    throw std::invalid_argument("RealDft: expected " + std::to_string(bins()) + " input bins and " +
                                std::to_string(n_) + " samples, got " + std::to_string(half_spectrum.size()) +
                                " and " + std::to_string(x.size()));
  }
  std::vector<std::complex<double>>& full = impl_->full;
  for (std::size_t k = 0; k < half_spectrum.size(); ++k) full[k] = half_spectrum[k];
  for (std::size_t k = half_spectrum.size(); k < n_; ++k) full[k] = std::conj(half_spectrum[n_ - k]);
  if (impl_->time.size() != n_) impl_->time.resize(n_);
  // Eigen's inverse (default flags) includes the 1/N.
  impl_->fft.inv(impl_->time.data(), full.data(), static_cast<Eigen::Index>(n_));
  for (std::size_t i = 0; i < n_; ++i) x[i] = impl_->time[i].real();
}

std::size_t fast_dft_length(std::size_t n) {
  for (std::size_t m = std::max<std::size_t>(n, 1);; ++m) {
    std::size_t r = m;
    for (std::size_t p : {2u, 3u, 5u}) {
      while (r % p == 0) r /= p;
    }
    if (r == 1) return m;
  }
}

std::vector<std::complex<double>> real_dft(std::span<const double> x) {
  RealDft dft(x.size());
  std::vector<std::complex<double>> out(dft.bins());
  dft.transform(x, out);
  return out;
}

}  // namespace pneuma::analysis
