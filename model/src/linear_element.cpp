#include "pneuma/model/linear_element.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <unsupported/Eigen/MatrixFunctions>

namespace pneuma::model {

void discretise_zoh(const Eigen::Matrix2d& a, const Eigen::Vector2d& b, double period_s, Eigen::Matrix2d& ad,
                    Eigen::Vector2d& bd) {
  Eigen::Matrix3d aug = Eigen::Matrix3d::Zero();
  aug.topLeftCorner<2, 2>() = a * period_s;
  aug.topRightCorner<2, 1>() = b * period_s;
  const Eigen::Matrix3d e = aug.exp();
  ad = e.topLeftCorner<2, 2>();
  bd = e.topRightCorner<2, 1>();
}

LinearElement::LinearElement(const ElementParams& p, double period_s) : p_(p), period_s_(period_s) {
  auto bad = [](const std::string& what) { throw std::invalid_argument(what); };
  const double m = p.m, c = p.c, k = p.k;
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
    // C ż = v − K z: z(k+1) = e z(k) + (1 − e)/K v, e = exp(−K T / C).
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
    case ElementOrder::second_order: return x_[0] / p_.m;
    case ElementOrder::first_order: return (v - p_.k * x_[1]) / p_.c;
    case ElementOrder::static_gain: break;
  }
  return 0.0;
}

void LinearElement::rest_at(double z0) noexcept {
  if (order_ == ElementOrder::second_order) x_ << 0.0, p_.m * z0;
  else if (order_ == ElementOrder::first_order) x_ << 0.0, z0;
}

ElementSensitivity LinearElement::sensitivity() const {
  if (order_ != ElementOrder::second_order)
    throw std::invalid_argument("sensitivities of (Ad, Bd) need a second-order element (M > 0)");
  const double m = p_.m, c = p_.c, k = p_.k, t = period_s_;
  Eigen::Matrix3d f = Eigen::Matrix3d::Zero();
  f.topLeftCorner<2, 2>() = a_ * t;
  f(0, 2) = t;
  // ∂F/∂θ: only A depends on (M, C, K); B = [1, 0]ᵀ does not.
  Eigen::Matrix3d df[3];
  for (auto& x : df) x.setZero();
  df[0](0, 0) = c / (m * m) * t;  // ∂/∂M
  df[0](0, 1) = k / (m * m) * t;
  df[1](0, 0) = -t / m;  // ∂/∂C
  df[2](0, 1) = -t / m;  // ∂/∂K
  ElementSensitivity s;
  for (int j = 0; j < 3; ++j) {
    Eigen::Matrix<double, 6, 6> big = Eigen::Matrix<double, 6, 6>::Zero();
    big.topLeftCorner<3, 3>() = f;
    big.bottomRightCorner<3, 3>() = f;
    big.topRightCorner<3, 3>() = df[j];
    const Eigen::Matrix<double, 6, 6> eb = big.exp();
    const Eigen::Matrix3d de = eb.topRightCorner<3, 3>();
    s.dad[j] = de.topLeftCorner<2, 2>();
    s.dbd[j] = de.topRightCorner<2, 1>();
  }
  return s;
}

}  // namespace pneuma::model
