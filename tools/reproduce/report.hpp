// metrics.csv (one row per case) and REPORT.md (the figures, the metrics per figure, the
// §4.6 stability numbers and the paper's claims with a verdict computed from the runs).
#pragma once

#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "cases.hpp"
#include "plots.hpp"

namespace pneuma::reproduce {

struct ReportInfo {
  std::string configs, only;
  unsigned jobs = 1;
  double wall_s = 0.0;
  bool plotted = false;
  std::string plot_note;
};

/// A file to write; throws std::runtime_error naming it when it cannot be opened.
std::ofstream open_output(const std::string& path);
/// The supervisor's reason code as a word ("force", "angle", ...; "" for 0).
const char* trip_name(int reason);
/// "%.4g" or "—" for NaN, "inf" for an infinite value.
std::string fmt(double v);

void write_metrics_csv(const std::string& path, const std::vector<CaseRun>& runs);
void write_report(const std::string& path, const std::vector<CaseRun>& runs,
                  const std::map<std::string, FigureSpec>& figs, const ReportInfo& info);

}  // namespace pneuma::reproduce
