#include "report.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "claims.hpp"

namespace pneuma::reproduce {

namespace {

std::string csv_num(double v) {
  if (std::isnan(v)) return "";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

const char* controller_label(const std::string& c) {
  return c == "conventional" ? "conventional" : c == "planned" ? "conventional, planned law" : c == "working" ? "HA working" : "HA as printed";
}

}  // namespace

std::ofstream open_output(const std::string& path) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write '" + path + "'");
  return f;
}

const char* trip_name(int reason) {
  switch (reason) {
    case 1: return "non-finite";
    case 2: return "force";
    case 3: return "angle";
    case 4: return "stale";
    default: return "";
  }
}

std::string fmt(double v) {
  if (std::isnan(v)) return "—";
  if (std::isinf(v)) return "inf";
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

void write_metrics_csv(const std::string& path, const std::vector<CaseRun>& runs) {
  auto f = open_output(path);
  f << "case,figure,plant,object,controller,force_ref_n,first_contact_s,impact_peak_n,max_force_n,steady_rms_n,"
       "steady_max_n,steady_window_s,settle_s,safety_hit,trip_s,trip_reason,faulted,alpha2_end,duration_s,wall_s,error\n";
  for (const auto& r : runs) {
    const auto& m = r.m;
    const double a2 = r.alpha[2].empty() ? NAN : r.alpha[2].back();
    f << r.id.name << ',' << r.id.figure << ',' << r.id.plant << ',' << r.id.object << ',' << r.id.controller << ','
      << csv_num(r.sig.force_ref) << ',' << csv_num(m.first_contact_s) << ',' << csv_num(m.impact_peak_n) << ','
      << csv_num(m.max_force_n) << ',' << csv_num(m.steady_rms_n) << ',' << csv_num(m.steady_max_n) << ','
      << csv_num(m.steady_s) << ',' << csv_num(m.settle_s) << ',' << (m.safety_hit ? 1 : 0) << ','
      << csv_num(m.trip_s) << ',' << trip_name(m.trip_reason) << ',' << (r.faulted ? 1 : 0) << ',' << csv_num(a2) << ',' << csv_num(r.duration_s) << ',' << csv_num(r.wall_s) << ','
      << '"' << r.error << "\"\n";
  }
}

void write_report(const std::string& path, const std::vector<CaseRun>& runs,
                  const std::map<std::string, FigureSpec>& figs, const ReportInfo& info) {
  auto f = open_output(path);
  char wall[64];
  std::snprintf(wall, sizeof wall, "%.1f s", info.wall_s);
  f << "# Reproduction of the paper's simulations and experiments\n\n"
    << "Written by `pneuma reproduce` from the graphs in `" << info.configs << "` (cases matching `" << info.only
    << "`): " << runs.size() << " runs and " << figs.size() << " figures in " << wall << " on " << info.jobs
    << " threads" << (info.plotted ? "" : " (" + info.plot_note + ")") << ".\n\n"
    << "Measures (per case and controller, from the logged signals at 1 ms; F is the measured force the controller "
       "sees): **impact** = largest F within 0.5 s of the first contact; **RMS / max** = the error F − F_r (RMS and largest magnitude) over the steady "
       "window (the samples where the plan demands contact, θ_p past the environment, less the first 1 s of each "
       "such episode); **settle** = time from the first contact until the error stays within 0.1 N for 0.5 s; "
       "**max F** = largest F of the run; **trip** = the safety supervisor tripped (reason: force above 30 N, angle beyond ±35°, ...) and when; on the wrist a trip exhausts the muscles, so the measures after it say nothing about the controller (on the servo the supervisor only watches); α2 at the end.\n\n";
  f << "## Claims and verdicts\n\n" << claims_markdown(runs) << "\n";
  f << "## Why the HA controller as printed fails (DESIGN.md §4.6)\n\n" << stability_markdown() << "\n";
  f << "## Figures\n\n";
  for (const auto& [g, spec] : figs) {
    f << "### " << spec.title << "\n\n";
    if (info.plotted) f << "![" << g << "](" << g << ".png)\n\n";
    f << "| case | controller | impact (N) | RMS (N) | max (N) | settle (s) | max F (N) | trip | α2 end | note |\n"
      << "|---|---|---|---|---|---|---|---|---|---|\n";
    for (const CaseRun* r : spec.runs) {
      const auto& m = r->m;
      std::string note = r->faulted ? "fault: " + r->fault : "";
      f << "| " << r->id.name << " | " << controller_label(r->id.controller) << " | " << fmt(m.impact_peak_n) << " | "
        << fmt(m.steady_rms_n) << " | " << fmt(m.steady_max_n) << " | " << fmt(m.settle_s) << " | " << fmt(m.max_force_n)
        << " | " << (m.safety_hit ? std::string(trip_name(m.trip_reason)) + " at " + fmt(m.trip_s) + " s" : "no") << " | " << (r->alpha[2].empty() ? "—" : fmt(r->alpha[2].back()))
        << " | " << note << " |\n";
    }
    f << "\n";
  }
}

}  // namespace pneuma::reproduce
