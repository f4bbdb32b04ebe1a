#include "pneuma/ident/job.hpp"

#include <cmath>
#include <filesystem>
#include <optional>

#include "pneuma/base/files.hpp"
#include "pneuma/base/text.hpp"
#include "pneuma/base/units.hpp"
#include "pneuma/base/yaml_tree.hpp"

namespace pneuma::ident {

double parse_value(const std::string& text, const std::string& unit, const std::string& what) {
  std::string why;
  if (const auto v = convert_to(text, unit, why); v && std::isfinite(*v)) return *v;
  if (why.empty()) why = "not a finite number";
  throw InputError(what + ": '" + text + "': " + why);
}

double parse_scale(const std::string& text, const std::string& si_unit, const std::string& what) {
  // a unit alone is one of it ("mm" = 1 mm); a number, with or without a unit, is itself
  const std::string q = parse_quantity(text) ? text : "1 " + text;
  std::string why;
  if (const auto v = convert_to(q, si_unit, why); v && std::isfinite(*v)) return *v;
  throw InputError(what + ": '" + text + "' is no scale to " + si_unit + " (" + (why.empty() ? "not finite" : why) +
                   "); give a number (0.1), a quantity (10mm) or a unit (mm)");
}

const char* role_unit(const std::string& role) {
  return role == "x" || role == "y" ? "m" : role == "t" ? "s" : "N";
}

namespace {

// Reads typed values out of the job file's tree; every error goes to `d`, located.
struct Reader {
  Diagnostics& d;
  void fail(const YNode& n, const std::string& what) const { d.error(n.loc, what); }
  bool scalar(const YNode& n, const std::string& key, const char* what) const {
    if (n.is_scalar()) return true;
    fail(n, "'" + key + "' must be " + what + ", not " + n.type_name());
    return false;
  }
  std::optional<double> real(const YNode& n, const std::string& key, const std::string& unit) const {
    if (!scalar(n, key, unit.empty() ? "a number" : ("a number in " + unit).c_str())) return std::nullopt;
    try {
      return parse_value(n.scalar, unit, "'" + key + "'");
    } catch (const InputError& e) {
      fail(n, e.what());
    }
    return std::nullopt;
  }
  std::optional<int> integer(const YNode& n, const std::string& key) const {
    const auto v = real(n, key, "");
    if (v && (*v != std::floor(*v) || std::abs(*v) > 1e9)) {
      fail(n, "'" + key + "' must be a whole number (got " + n.scalar + ")");
      return std::nullopt;
    }
    if (v) return static_cast<int>(*v);
    return std::nullopt;
  }
  std::optional<bool> flag(const YNode& n, const std::string& key) const {
    if (!scalar(n, key, "true or false")) return std::nullopt;
    for (const char* t : {"true", "True", "TRUE", "yes", "Yes", "on"})
      if (n.scalar == t) return true;
    for (const char* f : {"false", "False", "FALSE", "no", "No", "off"})
      if (n.scalar == f) return false;
    fail(n, "'" + key + "' must be true or false (got '" + n.scalar + "')");
    return std::nullopt;
  }
  std::optional<std::string> text(const YNode& n, const std::string& key, std::vector<std::string> choices = {}) const {
    if (!scalar(n, key, "a string")) return std::nullopt;
    if (choices.empty()) return n.scalar;
    for (const auto& c : choices)
      if (n.scalar == c) return n.scalar;
    fail(n, "'" + key + "' is '" + n.scalar + "'; accepted: " + join(choices));
    return std::nullopt;
  }
  bool map(const YNode& n, const std::string& what) const {
    if (n.is_map()) return true;
    fail(n, what + " must be a mapping of key: value, not " + n.type_name());
    return false;
  }
};

template <class T, class F>
void assign(const std::optional<T>& v, F&& f) {
  if (v) f(*v);
}

const std::vector<std::string> kKeys = {
    "model",     "files",     "columns",  "from",     "to",           "resample",     "lowpass",
    "validation", "knots",    "bilateral", "sg_window", "contact_threshold", "fix",     "init",
    "loss",      "loss_scale", "max_iterations", "normalise", "length_unit", "segment", "continuity",
    "out",       "block",     "lever",    "axis",     "plots",        "progress",     "min_fit"};

void read_columns(const Reader& rd, const YNode& v, Job& job) {
  if (!rd.map(v, "'columns'")) return;
  for (const auto& [role_key, spec] : v.map) {
    const std::string& role = role_key.scalar;
    if (role != "t" && role != "x" && role != "f" && role != "u" && role != "y") {
      rd.fail(role_key, "unknown column role '" + role + "' (accepted: t, x, f, u, y)");
      continue;
    }
    Channel ch;
    if (spec.is_scalar()) {
      ch.column = spec.scalar;
    } else if (rd.map(spec, "column '" + role + "'")) {
      for (const auto& [ck, cv] : spec.map) {
        if (ck.scalar == "column") assign(rd.text(cv, "column"), [&](const std::string& s) { ch.column = s; });
        else if (ck.scalar == "scale") {
          if (rd.scalar(cv, "scale", "a number or a unit")) try {
              ch.scale = parse_scale(cv.scalar, role_unit(role), "'scale'");
            } catch (const InputError& e) {
              rd.fail(cv, e.what());
            }
        } else if (ck.scalar == "offset") assign(rd.real(cv, "offset", role_unit(role)), [&](double x) { ch.offset = x; });
        else rd.fail(ck, "unknown key '" + ck.scalar + "' in column '" + role + "' (accepted: column, scale, offset)");
      }
    } else {
      continue;
    }
    if (ch.column.empty()) {
      rd.fail(spec, "column '" + role + "' names no column");
      continue;
    }
    if (role == "t") {
      if (!(ch.scale > 0.0)) {  // time would stand still or run backwards
        rd.fail(spec, "column 't': the scale must be positive (seconds per unit of the column, e.g. ms), not " +
                          format_number(ch.scale, 9));
        continue;
      }
      job.data.time_column = ch.column;
      job.data.time_scale = ch.scale;
    } else {
      job.data.channels[role] = ch;
    }
  }
}

}  // namespace

void read_job_file(const std::string& path, Job& job) {
  Diagnostics d;
  YNode root;
  try {
    // a regular file of bounded size (never a FIFO or /dev/zero), parsed with the graphs'
    // limits on nodes and aliases
    root = parse_yaml(read_regular_file(path, kMaxYamlBytes, "job file"), path, d);
  } catch (const std::runtime_error& e) {
    throw InputError(located(path, 0, 0, e.what()));
  }
  const Reader rd{d};
  const std::filesystem::path base = std::filesystem::path(path).parent_path();
  auto rel = [&](const std::string& f) {
    const std::filesystem::path p(f);
    return p.is_absolute() ? f : (base / p).lexically_normal().string();
  };
  auto both = [&](auto fn) {
    fn(job.env.control);
    fn(job.ham.control);
  };
  if (d.empty() && !root.is_map()) rd.fail(root, "the job file must be a mapping of key: value, not " + std::string(root.type_name()));
  for (const auto& entry : root.map) {
    const YNode &key = entry.first, &v = entry.second;  // named, not bound: clang 14 captures no bindings
    const std::string& k = key.scalar;
    if (k == "model") assign(rd.text(v, k, {"linear", "cubic", "hammerstein"}), [&](const std::string& s) { job.model = s; });
    else if (k == "files") {
      job.files.clear();
      if (v.is_scalar()) job.files.push_back(rel(v.scalar));
      else if (v.is_seq())
        for (const auto& f : v.seq) assign(rd.text(f, "files[]"), [&](const std::string& s) { job.files.push_back(rel(s)); });
      else rd.fail(v, "'files' must be a file name or a list of them");
    } else if (k == "columns") read_columns(rd, v, job);
    else if (k == "from") assign(rd.real(v, k, "s"), [&](double x) { job.data.t_begin = x; });
    else if (k == "to") assign(rd.real(v, k, "s"), [&](double x) { job.data.t_end = x; });
    else if (k == "resample") {
      assign(rd.real(v, k, "s"), [&](double x) {
        if (x > 0.0) job.data.resample_s = x;
        else rd.fail(v, "'resample' must be a period > 0 s (e.g. 0.001); leave it out to keep the log's own step");
      });
    } else if (k == "lowpass") {
      assign(rd.real(v, k, "Hz"), [&](double x) {
        if (x > 0.0) job.data.lowpass_hz = x;
        else rd.fail(v, "'lowpass' must be a cutoff > 0 Hz; leave it out for no filter");
      });
    } else if (k == "min_fit") {
      assign(rd.real(v, k, ""), [&](double x) {
        if (x <= 100.0) job.min_fit = x;
        else rd.fail(v, "'min_fit' is a fit % of at most 100");
      });
    } else if (k == "validation") assign(rd.real(v, k, ""), [&](double x) { both([&](auto& c) { c.validation = x; }); });
    else if (k == "knots") assign(rd.integer(v, k), [&](int x) { job.env.stiffness_knots = x; });
    else if (k == "bilateral") assign(rd.flag(v, k), [&](bool b) { job.env.unilateral = !b; });
    else if (k == "sg_window") assign(rd.integer(v, k), [&](int x) { job.env.sg_window = x; });
    else if (k == "contact_threshold") assign(rd.real(v, k, "N"), [&](double x) { job.env.contact_threshold_n = x; });
    else if (k == "fix" || k == "init") {
      if (rd.map(v, "'" + k + "'"))
        for (const auto& [name, val] : v.map)
          if (rd.scalar(val, name.scalar, "a number")) job.settings.push_back({name.scalar, val.scalar, k == "fix", val.loc, ""});
    } else if (k == "loss")
      assign(rd.text(v, k, {"none", "huber", "cauchy", "soft_l1"}), [&](const std::string& s) { both([&](auto& c) { c.loss = s; }); });
    else if (k == "loss_scale") assign(rd.real(v, k, ""), [&](double x) { both([&](auto& c) { c.loss_scale = x; }); });
    else if (k == "max_iterations") assign(rd.integer(v, k), [&](int x) { both([&](auto& c) { c.max_iterations = x; }); });
    else if (k == "normalise")
      assign(rd.text(v, k, {"alpha2", "mass"}), [&](const std::string& s) {
        job.ham.normalisation = s == "mass" ? Normalisation::mass : Normalisation::alpha2;
      });
    else if (k == "length_unit")
      assign(rd.text(v, k, {"m", "mm"}), [&](const std::string& s) { job.ham.length_unit = job.target.length_unit = s; });
    else if (k == "segment") assign(rd.integer(v, k), [&](int x) { job.ham.segment_samples = x; });
    else if (k == "continuity") assign(rd.real(v, k, ""), [&](double x) { job.ham.continuity_weight = x; });
    else if (k == "out") assign(rd.text(v, k), [&](const std::string& s) { job.out_dir = rel(s); });
    else if (k == "block") assign(rd.text(v, k), [&](const std::string& s) { job.target.block = s; });
    else if (k == "lever") assign(rd.real(v, k, "m"), [&](double x) { job.target.lever_m = x; });
    else if (k == "axis") assign(rd.text(v, k, {"x", "y"}), [&](const std::string& s) { job.target.axis = s == "y" ? 1 : 0; });
    else if (k == "plots") assign(rd.flag(v, k), [&](bool b) { job.plots = b; });
    else if (k == "progress") {
      assign(rd.flag(v, k), [&](bool b) {
        job.progress_auto = false;
        both([&](auto& c) { c.progress = b; });
      });
    } else
      rd.fail(key, "unknown key '" + k + "' (accepted: " + join(kKeys) + ")");
  }
  if (!d.empty()) {
    std::string all = d.str();
    if (!all.empty() && all.back() == '\n') all.pop_back();
    throw InputError(all);
  }
}

namespace {

// The unit a fixed or initial value of `name` is given in: SI for the environment, the
// model's length unit for the Hammerstein element; "?" for a name of no model.
std::string param_unit(std::string name, bool hammerstein, const std::string& lu) {
  if (const auto b = name.find('['); b != std::string::npos) name.resize(b);  // K_e[2]: a knot
  if (!hammerstein) {
    if (name == "K_e") return "N/m";
    if (name == "K3_e") return "N/m^3";
    if (name == "C_e") return "N*s/m";
    if (name == "M_e") return "kg";
    if (name == "x_e") return "m";
    return "?";
  }
  if (name == "alpha4") return "1/N^2";
  if (name == "alpha3") return "1/N";
  if (name == "alpha2") return "";
  if (name == "alpha1") return "N";
  if (name == "M") return "N*s^2/" + lu;
  if (name == "C") return "N*s/" + lu;
  if (name == "K") return "N/" + lu;
  return "?";
}

}  // namespace

void finish_job(Job& job) {
  const bool ham = job.model == "hammerstein";
  if (job.target.block.empty()) job.target.block = ham ? "imp" : "servo";
  std::vector<std::string> errors;
  for (const auto& s : job.settings) {
    const std::string unit = param_unit(s.name, ham, job.ham.length_unit);
    const std::string where = s.where.file.empty() ? s.option + " " + s.name + "=" + s.text : "";
    auto error = [&](const std::string& what) {
      errors.push_back(s.where.file.empty() ? "pneuma identify: error: " + where + ": " + what
                                            : located(s.where.file, s.where.line, s.where.col, what));
    };
    if (unit == "?") {
      error("the " + job.model + " model has no parameter '" + s.name + "' (" +
            (ham ? "alpha4, alpha3, alpha2, alpha1, M, C, K" : "K_e, K3_e, C_e, M_e, x_e, K_e[i] with --knots") + ")");
      continue;
    }
    try {
      const double v = parse_value(s.text, unit, "'" + s.name + "'");
      auto& m = ham ? (s.fix ? job.ham.fixed : job.ham.init) : (s.fix ? job.env.fixed : job.env.init);
      m[s.name] = v;
    } catch (const InputError& e) {
      error(e.what());
    }
  }
  if (!errors.empty()) throw InputError(join(errors, "\n"));
  if (ham) {
    job.data.channels.erase("x");
    job.data.channels.erase("f");
    if (!job.data.channels.count("u")) job.data.channels["u"] = {"imp.force_error", 1.0, 0.0};
    if (!job.data.channels.count("y")) job.data.channels["y"] = {"imp.dx", 1.0, 0.0};
  } else {
    job.data.channels.erase("u");
    job.data.channels.erase("y");
    if (!job.data.channels.count("f")) job.data.channels["f"] = {"ft.force", 1.0, 0.0};
    if (!job.data.channels.count("x"))
      throw InputError("the environment models need the motion column: give --x COLUMN (e.g. --x 'enc.theta[1]' "
                       "--x-scale 0.1 for the arc length of θ_Y at a 0.1 m lever)");
  }
}

}  // namespace pneuma::ident
