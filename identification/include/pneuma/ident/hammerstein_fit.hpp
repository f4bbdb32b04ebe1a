// The Hammerstein impedance model (paper eq. 8–12, DESIGN.md §4.3–4.4) from the force
// error F_e [N] (role "u") and the position correction Δx' [m] (role "y"):
//   V_e = α4 F_e³ + α3 F_e² + α2 F_e + α1,   M' Δẍ' + C' Δẋ' + K' Δx' = V_e,
// discretised exactly with V_e held over each sample (zero-order hold), Δx'(k) from the
// state before V_e(k) — what plugins/impedance's linear element computes — in the length
// unit `length_unit` (the impedance block's, default mm: K' in N/mm).
// Scale: α and (M', C', K') share a factor; fix α2 = 1 (default) or M' = 1.
// Fitted by the simulation error over the trajectory (Ceres, trust region, bounds
// M', C', K' > 0, forward sensitivities for the Jacobian); the initial guess is an
// equation-error (ARX) fit, which at 1 ms is biased and only a start. Long records are
// cut into segments of `segment_samples` with their own initial state [Δẋ', Δx'] (multiple
// shooting); continuity residuals w·[τ(Δẋ'end − Δẋ'0next), Δx'end − Δx'0next], τ = 10 T,
// tie a segment's end to the next one's start.
#pragma once

#include <map>
#include <span>
#include <string>
#include <vector>

#include "pneuma/ident/dataset.hpp"
#include "pneuma/ident/environment_fit.hpp"
#include "pneuma/ident/result.hpp"

namespace pneuma::ident {

enum class Normalisation { alpha2, mass };

struct HammersteinOptions {
  Normalisation normalisation = Normalisation::alpha2;
  std::string length_unit = "mm";  ///< m or mm
  int segment_samples = 2000;
  double continuity_weight = 10.0;
  std::map<std::string, double> fixed;  ///< alpha4, alpha3, alpha2, alpha1, M, C, K
  std::map<std::string, double> init;
  FitControl control;
};

FitResult fit_hammerstein(const std::vector<Experiment>& data, const HammersteinOptions& o);

struct HammersteinModel {
  double alpha[4] = {0.0, 0.0, 1.0, 0.0};  ///< [α4, α3, α2, α1]
  double m = 1.0, c = 1.0, k = 1.0;        ///< M', C', K' (in the caller's length unit)
};

/// Δx'(k), k = 0 … n−1, for the input F_e(k) held over each period dt, from the state
/// [Δẋ'(0), Δx'(0)] = z0.
std::vector<double> simulate_hammerstein(const HammersteinModel& h, std::span<const double> fe, double dt,
                                         double z0_rate = 0.0, double z0 = 0.0);

}  // namespace pneuma::ident
