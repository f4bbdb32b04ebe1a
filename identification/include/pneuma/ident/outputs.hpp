// What `pneuma identify` writes: a YAML parameter file a graph includes
// (`include: [identified.yaml]`: blocks.BLOCK.params overrides), a JSON summary, the
// measured/model CSV, and SVG plots (measured vs model, residuals, static curve, residual
// autocorrelation with its 99 % band).
#pragma once

#include <string>
#include <vector>

#include "pneuma/ident/result.hpp"

namespace pneuma::ident {

struct YamlTarget {
  std::string block;     ///< block to override (servo for the environment, imp for Hammerstein)
  double lever_m = 0.0;  ///< > 0: x is arc length R θ; x_e becomes env_position on that circle
  int axis = 1;          ///< 0 = θ_X, 1 = θ_Y (the arc's joint axis)
  std::string length_unit = "mm";  ///< Hammerstein: the unit of M', C', K'
};

/// The graph-includable parameter file (comments carry σ, fit % and the source files).
std::string parameters_yaml(const FitResult& r, const YamlTarget& t, const std::vector<std::string>& files);
std::string summary_json(const FitResult& r, const std::vector<std::string>& files);
std::string traces_csv(const FitResult& r);

struct Series {
  std::string name;
  std::vector<double> x, y;
  std::string color;
};
/// A line plot (x/y autoscaled, at most ~4000 points drawn per series) as SVG text.
std::string svg_plot(const std::string& title, const std::string& xlabel, const std::string& ylabel,
                     const std::vector<Series>& series, const std::vector<double>& hlines = {});

/// Writes identified.yaml, summary.json, fit.csv and (plots) fit.svg, residuals.svg,
/// static.svg, acf.svg into dir (created). Returns the paths written. A rejected fit
/// (r.rejected) writes no identified.yaml, and removes one that an earlier run of
/// `pneuma identify` left in dir, so that no graph includes parameters the summary beside
/// them disowns.
std::vector<std::string> write_outputs(const std::string& dir, const FitResult& r, const YamlTarget& t,
                                       const std::vector<std::string>& files, bool plots,
                                       const std::string& yaml_name = "identified.yaml");

/// A human-readable report (parameters ± σ, paper units, fit %, whiteness, warnings).
std::string text_report(const FitResult& r);

}  // namespace pneuma::ident
