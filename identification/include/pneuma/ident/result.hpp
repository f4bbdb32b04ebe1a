// What a fit reports: parameters with standard deviations (Ceres covariance scaled by the
// residual variance), warnings, fit % on estimation and validation data, residual
// whiteness, and the traces the plots and the CSV are drawn from.
#pragma once

#include <limits>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "pneuma/ident/statistics.hpp"

namespace pneuma::ident {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Parameter {
  std::string name;  ///< e.g. K_e, C_e, x_e, alpha4, M
  std::string unit;  ///< of value and sigma (SI, or the Hammerstein model's length unit)
  double value = 0.0;
  double sigma = kNaN;  ///< NaN: not computed (fixed, or the covariance failed)
  std::string alt_unit;  ///< the paper's unit (N/mm …); empty: same as unit
  double alt_scale = 1.0;  ///< value in alt_unit = alt_scale · value
  bool fixed = false;
  bool at_bound = false;
  double truth_hint = kNaN;  ///< unused by fits; tests may fill it for printing
};

struct Trace {
  std::string file;
  std::vector<double> t, measured, model;
  std::size_t split = 0;  ///< first validation sample (== size: none)
};

struct FitResult {
  std::string model;   ///< linear, cubic, hammerstein
  std::string signal;  ///< what was fitted, with unit ("force [N]")
  std::vector<Parameter> params;
  std::vector<std::string> warnings;
  bool covariance_ok = false;
  double fit_estimation = kNaN, fit_validation = kNaN;  ///< fit %
  std::size_t n_estimation = 0, n_validation = 0;
  double residual_std = kNaN;  ///< on the estimation data, in the signal's unit
  Whiteness whiteness;         ///< of the estimation residual
  int iterations = 0;
  double initial_cost = 0.0, final_cost = 0.0, seconds = 0.0;
  std::string termination;
  std::vector<Trace> traces;
  std::vector<std::pair<double, double>> static_curve;  ///< (input, static output)
  std::string static_x, static_y;                       ///< axis labels
  std::vector<std::pair<std::string, double>> extra;    ///< model-specific numbers for the JSON
  std::string rejected;  ///< why the fit is unfit for use (judge_fit); "" = accepted

  const Parameter& param(const std::string& name) const;
};

/// The default of `--min-fit` [%]: a fit below it leaves more than a quarter of the
/// measured signal's variance unexplained (fit = 100 (1 − ‖y − ŷ‖/‖y − ȳ‖), so 50 % is a
/// residual half the signal's spread, R² = 0.75). A model that poor is no model of the
/// contact to tune a controller with; the fits of excited logs reach 90 % and more, an
/// unexcited record (the force never moves) lands far below zero.
inline constexpr double kDefaultMinFit = 50.0;

/// Sets r.rejected when the fit must not be used: the solver failed, a parameter is not
/// finite, or the fit % (on the validation data when there are any, else on the
/// estimation data) is undefined or below `min_fit_percent`.
void judge_fit(FitResult& r, double min_fit_percent);

/// Fills the fit-quality fields of `r`: fit % on estimation (y_est vs m_est) and
/// validation (y_val vs m_val, NaN when empty), sample counts, the residual's RMS and
/// its whiteness over `acf_lags` lags.
void set_fit_quality(FitResult& r, std::span<const double> y_est, std::span<const double> m_est,
                     std::span<const double> y_val, std::span<const double> m_val,
                     std::span<const double> residual, int acf_lags);

}  // namespace pneuma::ident
