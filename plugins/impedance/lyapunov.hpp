// The Lyapunov matrix of the Hammerstein adaptive law: P A + Aᵀ P = −Q (eq. 14).
//
// solve_lyapunov() solves eq. (14) for any Hurwitz 2×2 A and symmetric Q (the 3 unknowns
// of a symmetric P from a 3×3 linear system). For the A of eq. (11) and Q = I it gives
//   P11 = M'(K' + M') / (2 C' K'),  P12 = M' / (2 K')                 (eq. 15 as printed)
//   P22 = (K'(M' + K') + C'²) / (2 C' K')                             (DESIGN.md §4.3)
// The printed P22 = (M' + C' + K') / (2 C' K') solves eq. (14) only at K' = C' = M' = 1;
// p_eq15_printed() keeps it for `mode: paper` and for the test that shows the difference.
#pragma once

#include <Eigen/Core>

#include "pneuma/model/linear_element.hpp"

namespace pneuma::impedance {

/// P with P A + Aᵀ P = −Q. Throws std::invalid_argument when the system is singular
/// (A has eigenvalues λi + λj = 0, e.g. C' = 0).
Eigen::Matrix2d solve_lyapunov(const Eigen::Matrix2d& a, const Eigen::Matrix2d& q);

/// Closed form for the A of eq. (11) of the element (M', C', K'), Q = I (P11, P12 of
/// eq. 15; P22 of DESIGN §4.3).
Eigen::Matrix2d p_closed_form(const model::ElementParams& e);

/// Eq. (15) exactly as printed (P22 = (M' + C' + K') / (2 C' K')).
Eigen::Matrix2d p_eq15_printed(const model::ElementParams& e);

}  // namespace pneuma::impedance
