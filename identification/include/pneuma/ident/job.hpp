// An identification job: what to fit, to which files, with which columns and options.
// Given on the command line, in a small YAML job file (`pneuma identify --job FILE`), or
// both (the command line overrides the file). Job file keys (all optional but model and
// files; paths relative to the job file):
//   model: linear | cubic | hammerstein
//   files: [a.csv, b.csv]            # several experiments are fitted jointly
//   columns: {t: t, x: {column: enc.theta[1], scale: 0.1}, f: ft.force}   # or u, y
//   from: 1.0   to: 20.0   resample: 0.001   lowpass: 50   validation: 0.3
//   knots: 1   bilateral: false   sg_window: 21   contact_threshold: 0.5
//   fix: {M_e: 0}   init: {K_e: 1e4}   loss: none   loss_scale: 1   max_iterations: 100
//   normalise: alpha2 | mass   length_unit: mm   segment: 2000   continuity: 10
//   out: DIR   block: servo   lever: 0.1   axis: y   plots: true   progress: false
//   min_fit: 50                      # % below which the fit is rejected (exit 1, no YAML)
// Errors: FILE:LINE:COL: error: ... for unknown keys, duplicates and wrong types.
#pragma once

#include <string>
#include <vector>

#include "pneuma/ident/dataset.hpp"
#include "pneuma/ident/environment_fit.hpp"
#include "pneuma/ident/hammerstein_fit.hpp"
#include "pneuma/ident/outputs.hpp"

namespace pneuma::ident {

struct Job {
  std::string model;
  std::vector<std::string> files;
  DataOptions data;
  EnvOptions env;
  HammersteinOptions ham;
  std::string out_dir = "identify-out";
  YamlTarget target;
  bool plots = true;
  bool progress_auto = true;  ///< progress line when the record is long (≥ 50 000 samples)
  double min_fit = kDefaultMinFit;  ///< % (judge_fit)
};

/// Reads a job file into `job` (fields it names replace the defaults).
void read_job_file(const std::string& path, Job& job);
/// "10", "-0.5", or a unit such as "mm", "rad"→ handled by callers: a scale factor from a
/// number or a length/force unit name ("mm" = 0.001). InputError naming `what` otherwise.
double parse_scale(const std::string& text, const std::string& what);
/// Defaults that depend on the model (block name, columns of pneuma's impedance block).
void finish_job(Job& job);

}  // namespace pneuma::ident
