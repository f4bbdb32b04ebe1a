// The paper's claims, each checked against the runs with a plain verdict, and the
// linearised-loop stability numbers of DESIGN.md §4.6 for the paper's and the working
// linear element.
#pragma once

#include <string>
#include <vector>

#include "cases.hpp"

namespace pneuma::reproduce {

/// Routh–Hurwitz of M's³ + C's² + K's + α2·K_e·g: stable iff C'K' > M'·α2·K_e·g.
struct LoopMargin {
  double ck_over_m = 0.0;   ///< C'K'/M' [1/s]
  double loop_gain = 0.0;   ///< α2 K_e g [1/s]
  double ratio = 0.0;       ///< C'K'/(M' α2 K_e g); > 1 stable
  double alpha2_max = 0.0;  ///< largest stable α2
};
/// K' N/mm, C' N·s/mm, M' N·s²/mm, K_e N/mm, g 1/s.
LoopMargin loop_margin(double k, double c, double m, double alpha2, double ke, double g);

std::string stability_markdown();
std::string claims_markdown(const std::vector<CaseRun>& runs);

}  // namespace pneuma::reproduce
