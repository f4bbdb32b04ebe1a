#include "impedance/linear_element.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <unsupported/Eigen/MatrixFunctions>

namespace pneuma::impedance {

void discretise_zoh(const Eigen::Matrix2d& a, const Eigen::Vector2d& b, double period_s,
                    Eigen::Matrix2d& ad, Eigen::Vector2d& bd) {
  Eigen::Matrix3d aug = Eigen::Matrix3d::Zero();
  aug.topLeftCorner<2, 2>() = a * period_s;
  aug.topRightCorner<2, 1>() = b * period_s;
  const Eigen::Matrix3d e = aug.exp();
  ad = e.topLeftCorner<2, 2>();
  bd = e.topRightCorner<2, 1>();
}

LinearElement::LinearElement(double m, double c, double k, double period_s) : m_(m), c_(c), k_(k) {
  auto bad = [](const std::string& what) { throw std::invalid_argument(what); };
  if (!(period_s > 0.0)) bad("period must be > 0 s");
  if (!(m >= 0.0)) bad("M_d must be >= 0 (got " + std::to_string(m) + ")");
  if (!(c >= 0.0)) bad("C_d must be >= 0 (got " + std::to_string(c) + ")");
  if (!(k >= 0.0)) bad("K_d must be >= 0 (got " + std::to_string(k) + ")");
  if (m > 0.0) {
    order_ = ElementOrder::second_order;
    a_ << -c / m, -k / m, 1.0, 0.0;
    discretise_zoh(a_, Eigen::Vector2d(1.0, 0.0), period_s, ad_, bd_);
    c_out_ << 0.0, 1.0 / m;
    d_ = 0.0;
  } else if (c > 0.0) {
    order_ = ElementOrder::first_order;
    // C Δẋ' = v − K Δx': Δx'(k+1) = e Δx'(k) + (1 − e)/K v, e = exp(−K T / C).
    const double e = std::exp(-k * period_s / c);
    a_ << 0.0, 0.0, 0.0, -k / c;
    ad_ << 0.0, 0.0, 0.0, e;
    bd_ << 0.0, k > 0.0 ? -std::expm1(-k * period_s / c) / k : period_s / c;
    c_out_ << 0.0, 1.0;
    d_ = 0.0;
  } else {
    if (!(k > 0.0)) bad("K_d must be > 0 when M_d = C_d = 0 (a static element Δx' = F_e/K_d)");
    order_ = ElementOrder::static_gain;
    d_ = 1.0 / k;
  }
}

double LinearElement::rate(double v) const noexcept {
  switch (order_) {
    case ElementOrder::second_order: return x_[0] / m_;
    case ElementOrder::first_order: return (v - k_ * x_[1]) / c_;
    case ElementOrder::static_gain: break;
  }
  return 0.0;
}

}  // namespace pneuma::impedance
