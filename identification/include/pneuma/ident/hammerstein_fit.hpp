// The Hammerstein impedance model (paper eq. 8–12, DESIGN.md §4.3–4.4) from the force
// error F_e [N] (role "u") and the position correction Δx' [m] (role "y"):
//   V_e = α4 F_e³ + α3 F_e² + α2 F_e + α1,   M' Δẍ' + C' Δẋ' + K' Δx' = V_e,
// discretised exactly with V_e held over each sample (zero-order hold), Δx'(k) from the
// state before V_e(k), in the length unit `length_unit` (the impedance block's, default
// mm: K' in N/mm). The model, its simulation and its sensitivities are pneuma's domain
// model (pneuma/model/hammerstein.hpp: model::HammersteinParams, model::simulate_hammerstein),
// the very code impedance.hammerstein steps, so that a fitted model drops into the block.
// Scale: α and (M', C', K') share a factor; fix α2 = 1 (default) or M' = 1.
// Fitted by the simulation error over the trajectory (Ceres, trust region, bounds
// M', C', K' > 0, forward sensitivities for the Jacobian); the initial guess is an
// equation-error (ARX) fit, which at 1 ms is biased and only a start. Long records are
// cut into segments of `segment_samples` with their own initial state [Δẋ', Δx'] (multiple
// shooting); continuity residuals w·[τ(Δẋ'end − Δẋ'0next), Δx'end − Δx'0next], τ = 10 T,
// tie a segment's end to the next one's start.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "pneuma/ident/dataset.hpp"
#include "pneuma/ident/environment_fit.hpp"
#include "pneuma/ident/result.hpp"
#include "pneuma/model/hammerstein.hpp"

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


}  // namespace pneuma::ident
