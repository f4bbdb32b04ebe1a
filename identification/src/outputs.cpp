#include "pneuma/ident/outputs.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "pneuma/ident/csv.hpp"

namespace pneuma::ident {

namespace {

std::string g(double v, int digits = 9) {
  if (!std::isfinite(v)) return "null";
  char b[40];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

std::string jstr(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    if (c == '\n') {
      o += "\\n";
      continue;
    }
    o += c;
  }
  return o + "\"";
}

const Parameter* find(const FitResult& r, const std::string& name) {
  for (const auto& p : r.params)
    if (p.name == name) return &p;
  return nullptr;
}

std::string pm(const Parameter& p) {
  std::string s = g(p.value * p.alt_scale, 6);
  if (std::isfinite(p.sigma)) s += " ± " + g(p.sigma * p.alt_scale, 2);
  if (p.fixed) s += " (fixed)";
  return s + " " + (p.alt_unit.empty() ? p.unit : p.alt_unit);
}

}  // namespace

std::string text_report(const FitResult& r) {
  std::ostringstream o;
  o << "model: " << r.model << "  (" << r.signal << ")\n";
  for (const auto& p : r.params) o << "  " << p.name << " = " << pm(p) << (p.at_bound ? "  [at bound]" : "") << "\n";
  o << "fit: " << g(r.fit_estimation, 4) << " % estimation (" << r.n_estimation << " samples), " << g(r.fit_validation, 4)
    << " % validation (" << r.n_validation << ")\n";
  o << "residual std " << g(r.residual_std, 4) << "; autocorrelation: " << r.whiteness.outside << " of "
    << (r.whiteness.acf.empty() ? 0 : r.whiteness.acf.size() - 1) << " lags outside the 99 % band ±"
    << g(r.whiteness.band, 3) << "\n";
  o << "solver: " << r.termination << ", " << r.iterations << " iterations, cost " << g(r.initial_cost, 4) << " → "
    << g(r.final_cost, 4) << ", " << g(r.seconds, 3) << " s\n";
  for (const auto& w : r.warnings) o << "warning: " << w << "\n";
  return o.str();
}

std::string parameters_yaml(const FitResult& r, const YamlTarget& t, const std::vector<std::string>& files) {
  std::ostringstream o;
  o << "# Written by `pneuma identify` (" << r.model << " model) from";
  for (const auto& f : files) o << " " << f;
  o << "\n# fit " << g(r.fit_estimation, 4) << " % (estimation), " << g(r.fit_validation, 4) << " % (validation)\n";
  for (const auto& p : r.params) o << "#   " << p.name << " = " << pm(p) << "\n";
  for (const auto& w : r.warnings) o << "# warning: " << w << "\n";
  o << "# Include it from a graph: include: [THIS_FILE]; the graph's own keys override it.\n";
  o << "blocks:\n  " << t.block << ":\n    params:\n";
  if (r.model == "hammerstein") {
    const std::string u = t.length_unit;
    o << "      length_unit: " << u << "\n";
    o << "      M_d: " << g(find(r, "M")->value) << "N*s^2/" << u << "\n";
    o << "      C_d: " << g(find(r, "C")->value) << "N*s/" << u << "\n";
    o << "      K_d: " << g(find(r, "K")->value) << "N/" << u << "\n";
    o << "      alpha0: [" << g(find(r, "alpha4")->value) << ", " << g(find(r, "alpha3")->value) << ", "
      << g(find(r, "alpha2")->value) << ", " << g(find(r, "alpha1")->value) << "]\n";
    return o.str();
  }
  // Environment: a time-varying stiffness becomes its mean (the plant models K(t) only as
  // a sinusoid); the knots are in the comments above and in summary.json.
  auto stiffness = [&](const std::string& name) {
    if (const Parameter* p = find(r, name)) return p->value;
    double s = 0.0;
    int n = 0;
    for (const auto& p : r.params)
      if (p.name.rfind(name + "[", 0) == 0) {
        s += p.value;
        ++n;
      }
    return n ? s / n : 0.0;
  };
  o << "      env_k_linear: " << g(stiffness("K_e")) << "N/m\n";
  o << "      env_k_cubic: " << g(r.model == "cubic" ? stiffness("K3_e") : 0.0) << "N/m^3\n";
  o << "      env_damping: " << g(find(r, "C_e")->value) << "N*s/m\n";
  o << "      env_mass: " << g(find(r, "M_e")->value) << "N*s^2/m\n";
  if (t.lever_m > 0.0) {
    const double th = find(r, "x_e")->value / t.lever_m, R = t.lever_m;
    o << "      env_geometry: arc\n      env_axis: " << (t.axis == 1 ? "y" : "x") << "\n";
    o << "      env_position: [" << g(t.axis == 1 ? R * std::sin(th) : 0.0) << ", "
      << g(t.axis == 1 ? 0.0 : -R * std::sin(th)) << ", " << g(R * std::cos(th)) << "]  # x_e = R θ_e on the "
      << g(R) << " m circle\n";
  } else {
    o << "      # x_e = " << g(find(r, "x_e")->value) << " m: give --lever to write it as env_position\n";
  }
  return o.str();
}

std::string summary_json(const FitResult& r, const std::vector<std::string>& files) {
  std::ostringstream o;
  o << "{\n  \"model\": " << jstr(r.model) << ",\n  \"signal\": " << jstr(r.signal) << ",\n  \"files\": [";
  for (std::size_t i = 0; i < files.size(); ++i) o << (i ? ", " : "") << jstr(files[i]);
  o << "],\n  \"parameters\": [\n";
  for (std::size_t i = 0; i < r.params.size(); ++i) {
    const Parameter& p = r.params[i];
    o << "    {\"name\": " << jstr(p.name) << ", \"value\": " << g(p.value, 12) << ", \"sigma\": " << g(p.sigma, 6)
      << ", \"unit\": " << jstr(p.unit) << ", \"fixed\": " << (p.fixed ? "true" : "false")
      << ", \"at_bound\": " << (p.at_bound ? "true" : "false");
    if (!p.alt_unit.empty())
      o << ", \"paper_value\": " << g(p.value * p.alt_scale, 12) << ", \"paper_sigma\": " << g(p.sigma * p.alt_scale, 6)
        << ", \"paper_unit\": " << jstr(p.alt_unit);
    o << "}" << (i + 1 < r.params.size() ? "," : "") << "\n";
  }
  o << "  ],\n  \"accepted\": " << (r.rejected.empty() ? "true" : "false") << ", \"rejected\": " << jstr(r.rejected)
    << ",\n  \"covariance_ok\": " << (r.covariance_ok ? "true" : "false") << ",\n";
  o << "  \"fit_percent\": {\"estimation\": " << g(r.fit_estimation, 6) << ", \"validation\": " << g(r.fit_validation, 6)
    << "},\n  \"samples\": {\"estimation\": " << r.n_estimation << ", \"validation\": " << r.n_validation << "},\n";
  o << "  \"residual_std\": " << g(r.residual_std, 6) << ",\n  \"whiteness\": {\"band99\": " << g(r.whiteness.band, 6)
    << ", \"lags_outside\": " << r.whiteness.outside << ", \"acf\": [";
  for (std::size_t i = 0; i < r.whiteness.acf.size(); ++i) o << (i ? ", " : "") << g(r.whiteness.acf[i], 5);
  o << "]},\n  \"solver\": {\"termination\": " << jstr(r.termination) << ", \"iterations\": " << r.iterations
    << ", \"initial_cost\": " << g(r.initial_cost, 8) << ", \"final_cost\": " << g(r.final_cost, 8)
    << ", \"seconds\": " << g(r.seconds, 5) << "},\n  \"extra\": {";
  for (std::size_t i = 0; i < r.extra.size(); ++i)
    o << (i ? ", " : "") << jstr(r.extra[i].first) << ": " << g(r.extra[i].second, 10);
  o << "},\n  \"warnings\": [";
  for (std::size_t i = 0; i < r.warnings.size(); ++i) o << (i ? ", " : "") << jstr(r.warnings[i]);
  o << "]\n}\n";
  return o.str();
}

std::string traces_csv(const FitResult& r) {
  std::ostringstream o;
  o << "experiment,t,measured,model,residual,validation\n";
  for (std::size_t e = 0; e < r.traces.size(); ++e) {
    const Trace& tr = r.traces[e];
    for (std::size_t i = 0; i < tr.t.size(); ++i)
      o << e << ',' << g(tr.t[i], 12) << ',' << g(tr.measured[i], 10) << ',' << g(tr.model[i], 10) << ','
        << g(tr.measured[i] - tr.model[i], 6) << ',' << (i >= tr.split ? 1 : 0) << '\n';
  }
  return o.str();
}

std::vector<std::string> write_outputs(const std::string& dir, const FitResult& r, const YamlTarget& t,
                                       const std::vector<std::string>& files, bool plots,
                                       const std::string& yaml_name) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(located(dir, 0, 0, "cannot create the output folder: " + ec.message()));
  std::vector<std::string> written;
  auto put = [&](const std::string& name, const std::string& text) {
    const std::string path = (std::filesystem::path(dir) / name).string();
    std::ofstream f(path, std::ios::binary);
    f << text;
    if (!f) throw InputError(located(path, 0, 0, "cannot write the file"));
    written.push_back(path);
  };
  const std::string yaml_path = (std::filesystem::path(dir) / yaml_name).string();
  if (r.rejected.empty()) {
    put(yaml_name, parameters_yaml(r, t, files));
  } else {
    // a rejected fit gives no includable file, and an earlier one of ours beside this
    // summary would pass for it
    std::ifstream old(yaml_path);
    std::string first;
    if (old && std::getline(old, first) && first.rfind("# Written by `pneuma identify`", 0) == 0) {
      old.close();
      std::filesystem::remove(yaml_path, ec);
    }
  }
  put("summary.json", summary_json(r, files));
  put("fit.csv", traces_csv(r));
  if (!plots) return written;
  std::vector<Series> fit, res;
  for (std::size_t e = 0; e < r.traces.size(); ++e) {
    const Trace& tr = r.traces[e];
    const std::string tag = r.traces.size() > 1 ? " #" + std::to_string(e) : "";
    fit.push_back({"measured" + tag, tr.t, tr.measured, "#1f77b4"});
    fit.push_back({"model" + tag, tr.t, tr.model, "#d62728"});
    Series s{"residual" + tag, tr.t, {}, "#2ca02c"};
    for (std::size_t i = 0; i < tr.t.size(); ++i) s.y.push_back(tr.measured[i] - tr.model[i]);
    res.push_back(std::move(s));
  }
  put("fit.svg", svg_plot("measured vs model (" + r.model + "); validation after the split", "t [s]", r.signal, fit));
  put("residuals.svg", svg_plot("residuals", "t [s]", r.signal, res));
  Series sc{"static curve", {}, {}, "#9467bd"};
  for (const auto& [x, y] : r.static_curve) {
    sc.x.push_back(x);
    sc.y.push_back(y);
  }
  put("static.svg", svg_plot("static curve", r.static_x, r.static_y, {sc}));
  Series ac{"residual autocorrelation", {}, r.whiteness.acf, "#1f77b4"};
  for (std::size_t k = 0; k < r.whiteness.acf.size(); ++k) ac.x.push_back(static_cast<double>(k));
  put("acf.svg", svg_plot("residual autocorrelation, 99 % band", "lag [samples]", "r(k)/r(0)", {ac},
                          {r.whiteness.band, -r.whiteness.band}));
  return written;
}

}  // namespace pneuma::ident
