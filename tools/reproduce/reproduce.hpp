// The reproduction as a library: tools/cli's `pneuma reproduce` parses the command line
// into Options and calls run().
#pragma once

#include <string>

namespace pneuma::reproduce {

struct Options {
  std::string out = "reproduction";  ///< output folder (created)
  std::string only = "*";            ///< glob over case names
  std::string configs;               ///< folder of the case graphs; "" = ./configs/paper, else the source tree's
  unsigned jobs = 0;                 ///< threads; 0 = one per core
  bool plots = true;                 ///< run gnuplot
  bool list = false;                 ///< print the case names and return
  bool sweep = false;                ///< the family of sweep.hpp instead of the paper's cases
  bool outside = false;              ///< with sweep: the cases outside the family
};

/// Runs the cases and writes the report; the exit code: 0 ok, 1 when no case matches,
/// a case fails to load or run, or figures were asked for and gnuplot is missing or
/// failed (metrics.csv and REPORT.md are still written).
int run(const Options& o);

}  // namespace pneuma::reproduce
