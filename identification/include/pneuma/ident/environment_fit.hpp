// The environment from force and motion (paper eq. 2 and eq. 27, DESIGN.md §4.9):
//   F = max(0, K(t)·(K_e Δx + K3_e Δx³) + C_e Δẋ + M_e Δẍ) while Δx = x − x_e > 0, else 0
// (unilateral; `unilateral = false` drops the max and the contact test). x is the motion
// along the contact coordinate [m] (e.g. arc length R θ), F the force magnitude [N].
// Time-varying stiffness: with `stiffness_knots` = n ≥ 2 the stiffness (K_e for the linear
// model, K3_e for the cubic) is piecewise linear in time through n equally spaced knots
// over the estimation data, named K_e[0] … (held at the end values beyond them).
// Δẋ and Δẍ come from a Savitzky–Golay differentiator of x (cubic, `sg_window` samples):
// with a massless environment the model is algebraic in (x, ẋ, ẍ), so evaluating it on the
// measured motion is its simulation. Ceres, trust region (Levenberg–Marquardt), bounds
// K, C, M ≥ 0, an optional robust loss; analytic Jacobian.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "pneuma/ident/dataset.hpp"
#include "pneuma/ident/result.hpp"

namespace pneuma::ident {

enum class EnvModel { linear, cubic };

struct FitControl {
  double validation = 0.3;  ///< held-out fraction at the end of each experiment
  std::string loss = "none";  ///< none | huber | cauchy | soft_l1 (scale `loss_scale`)
  double loss_scale = 1.0;
  int max_iterations = 100;
  bool progress = false;  ///< a progress line on stderr per iteration
  int acf_lags = 50;
};

struct EnvOptions {
  EnvModel model = EnvModel::linear;
  int stiffness_knots = 1;
  bool unilateral = true;
  int sg_window = 21;
  double contact_threshold_n = 0.0;  ///< 0: max(0.5 N, 5 % of the largest force)
  std::map<std::string, double> fixed;  ///< K_e, K3_e, C_e, M_e, x_e held at a value
  std::map<std::string, double> init;   ///< initial values instead of the automatic ones
  FitControl control;
};

/// Experiments with roles "x" [m] and "f" [N]. Throws InputError when the data cannot
/// identify the model (too few contact samples: the message says how many are needed).
FitResult fit_environment(const std::vector<Experiment>& data, const EnvOptions& o);

/// The model's force for parameters p = [stiffness knots…, K_other, C_e, M_e, x_e] (the
/// layout the fit uses), for tests and the benchmark baseline.
struct EnvEval {
  EnvModel model = EnvModel::linear;
  bool unilateral = true;
  std::vector<double> knot_t;  ///< knot times (size 1: constant)
  double force(const double* p, double t, double x, double v, double a) const;
};

}  // namespace pneuma::ident
