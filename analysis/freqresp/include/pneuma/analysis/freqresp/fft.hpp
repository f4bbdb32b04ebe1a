// Real-input DFT with the sign and scaling used throughout this library:
//   X[k] = Σ_{n=0}^{N−1} x[n] e^{−j2πkn/N},  unscaled,  bin k at f = k/(N T).
// Any length N (Eigen's kissfft back end factors N; prime lengths fall back to O(N²) butterflies).
#pragma once

#include <complex>
#include <cstddef>
#include <memory>
#include <span>
#include <vector>

namespace pneuma::analysis {

/// A transform of one fixed length, reused over the segments or periods of a record.
class RealDft {
 public:
  explicit RealDft(std::size_t n);
  ~RealDft();
  RealDft(RealDft&&) noexcept;
  RealDft& operator=(RealDft&&) noexcept;

  std::size_t size() const { return n_; }
  /// Number of one-sided bins, ⌊N/2⌋ + 1.
  std::size_t bins() const { return n_ / 2 + 1; }

  /// Bins 0 … ⌊N/2⌋ of the DFT of x (x.size() == size(), out.size() == bins()).
  void transform(std::span<const double> x, std::span<std::complex<double>> out);

  /// x[n] = (1/N) Σ_k X[k] e^{+j2πkn/N} from bins 0 … ⌊N/2⌋ of a real signal's DFT (the other
  /// half by conjugate symmetry), so inverse(transform(x)) = x.
  void inverse(std::span<const std::complex<double>> half_spectrum, std::span<double> x);

 private:
  struct Impl;
  std::size_t n_;
  std::unique_ptr<Impl> impl_;
};

/// The smallest length ≥ n whose prime factors are 2, 3 and 5 only: a fast length for kissfft.
std::size_t fast_dft_length(std::size_t n);

/// Bins 0 … ⌊N/2⌋ of the DFT of x, N = x.size().
std::vector<std::complex<double>> real_dft(std::span<const double> x);

}  // namespace pneuma::analysis
