// The Ceres driver shared by the fits (internal): parameter blocks in scaled form
// (p = s ⊙ p̃, s chosen by each model so that every Jacobian column of the scaled
// problem has a comparable size: the covariance's rank test is not scale-free), fixed
// entries through SubsetManifold, bounds (TRUST_REGION only, DESIGN.md §3), a robust loss,
// a progress line, and the covariance scaled by the residual variance.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <ceres/ceres.h>

#include "pneuma/ident/environment_fit.hpp"
#include "pneuma/ident/result.hpp"

namespace pneuma::ident::detail {

struct Block {
  std::vector<double> scaled;  ///< p̃: what Ceres sees (set from `value` by prepare())
  std::vector<double> scale;   ///< s > 0
  std::vector<double> value;   ///< p: physical values (initial, then the result)
  std::vector<std::string> names, units, alt_units;
  std::vector<double> alt_scales;
  std::vector<char> fixed;
  std::vector<double> lower, upper;  ///< physical bounds (±inf: none)
  bool report = true;  ///< listed in the result (false: nuisance, e.g. initial states)
  int size() const { return static_cast<int>(value.size()); }
  /// Adds one entry; returns its index.
  int add(const std::string& name, double v, double s, const std::string& unit, const std::string& alt_unit = "",
          double alt_scale = 1.0);
};

/// The loss function of `control.loss` (nullptr for none); InputError for an unknown name.
ceres::LossFunction* make_loss(const FitControl& control);

/// Registers blocks (scaled), fixed entries and bounds with the problem.
void prepare(ceres::Problem& problem, std::vector<Block*>& blocks);

struct SolveStats {
  ceres::Solver::Summary summary;
  bool covariance_ok = false;
};

/// Solves, unscales into Block::value, computes σ = √(diag Cov · SSR/(N − p)) for the
/// reported blocks and fills r.params, r.warnings (bounds, identifiability, no convergence),
/// r.iterations, costs, termination. `n_data` counts the data residuals.
SolveStats solve_and_report(ceres::Problem& problem, std::vector<Block*>& blocks, const FitControl& control,
                            std::size_t n_data, bool sparse, FitResult& r);

}  // namespace pneuma::ident::detail
