#include "pneuma/ident/job.hpp"

#include <filesystem>
#include <set>

#include <yaml-cpp/yaml.h>

#include "pneuma/core/files.hpp"
#include "pneuma/core/units.hpp"
#include "pneuma/core/yaml_tree.hpp"

namespace pneuma::ident {

double parse_scale(const std::string& text, const std::string& what) {
  try {
    std::size_t pos = 0;
    const double v = std::stod(text, &pos);
    if (pos == text.size() && std::isfinite(v)) return v;
  } catch (const std::exception&) {
  }
  for (const char* target : {"m", "N", "s"}) {
    std::string why;
    if (auto v = convert_to("1" + text, target, why)) return *v;
  }
  throw InputError(what + ": '" + text + "' is neither a number nor a length, force or time unit (e.g. 0.1, mm, kN, ms)");
}

namespace {

struct Reader {
  std::string file;
  [[noreturn]] void fail(const YAML::Node& n, const std::string& what) const {
    const YAML::Mark m = n.Mark();
    throw InputError(located(file, m.line + 1, m.column + 1, what));
  }
  double real(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, "'" + key + "' must be a number");
    try {
      return parse_scale(n.Scalar(), "'" + key + "'");
    } catch (const InputError& e) {
      fail(n, e.what());
    }
  }
  int integer(const YAML::Node& n, const std::string& key) const {
    const double v = real(n, key);
    if (v != std::floor(v)) fail(n, "'" + key + "' must be a whole number (got " + n.Scalar() + ")");
    return static_cast<int>(v);
  }
  bool flag(const YAML::Node& n, const std::string& key) const {
    bool b = false;
    if (!n.IsScalar() || !YAML::convert<bool>::decode(n, b)) fail(n, "'" + key + "' must be true or false");
    return b;
  }
  std::string text(const YAML::Node& n, const std::string& key, std::initializer_list<const char*> choices = {}) const {
    if (!n.IsScalar()) fail(n, "'" + key + "' must be a string");
    if (choices.size() == 0) return n.Scalar();
    std::string list;
    for (const char* c : choices) {
      if (n.Scalar() == c) return n.Scalar();
      list += std::string(list.empty() ? "" : ", ") + c;
    }
    fail(n, "'" + key + "' is '" + n.Scalar() + "'; accepted: " + list);
  }
  /// Map entries, duplicates rejected (yaml-cpp accepts them silently).
  struct Entry {
    std::string key;
    YAML::Node key_node, value;
  };
  std::vector<Entry> entries(const YAML::Node& n, const std::string& what) const {
    if (!n.IsMap()) fail(n, what + " must be a mapping of key: value");
    std::vector<Entry> out;
    std::set<std::string> seen;
    for (auto it = n.begin(); it != n.end(); ++it) {
      const std::string k = it->first.Scalar();
      if (!seen.insert(k).second) fail(it->first, "duplicate key '" + k + "' in " + what);
      out.push_back({k, it->first, it->second});
    }
    return out;
  }
};

}  // namespace

void read_job_file(const std::string& path, Job& job) {
  Reader rd{path};
  YAML::Node root;
  try {
    // a regular file of bounded size (never a FIFO or /dev/zero); yaml-cpp's nodes share
    // an alias's target, and the reader walks only the keys it knows, so aliases cost nothing
    root = YAML::Load(read_regular_file(path, kMaxYamlBytes, "job file"));
  } catch (const YAML::Exception& e) {
    throw InputError(located(path, e.mark.line + 1, e.mark.column + 1, e.msg));
  } catch (const std::runtime_error& e) {
    throw InputError(located(path, 0, 0, e.what()));
  }
  const std::filesystem::path base = std::filesystem::path(path).parent_path();
  auto rel = [&](const std::string& f) {
    const std::filesystem::path p(f);
    return p.is_absolute() ? f : (base / p).lexically_normal().string();
  };
  for (const auto& [k, key, v] : rd.entries(root, "the job file")) {
    if (k == "model") job.model = rd.text(v, k, {"linear", "cubic", "hammerstein"});
    else if (k == "files") {
      job.files.clear();
      if (v.IsScalar()) job.files.push_back(rel(v.Scalar()));
      else if (v.IsSequence())
        for (const auto& f : v) job.files.push_back(rel(rd.text(f, "files[]")));
      else rd.fail(v, "'files' must be a file name or a list of them");
    } else if (k == "columns") {
      for (const auto& [role, role_key, spec] : rd.entries(v, "'columns'")) {
        static const std::set<std::string> roles{"t", "x", "f", "u", "y"};
        if (!roles.count(role)) rd.fail(role_key, "unknown column role '" + role + "' (accepted: t, x, f, u, y)");
        Channel ch;
        if (spec.IsScalar()) ch.column = spec.Scalar();
        else
          for (const auto& [ck, ck_node, cv] : rd.entries(spec, "column '" + role + "'")) {
            if (ck == "column") ch.column = rd.text(cv, ck);
            else if (ck == "scale") ch.scale = rd.real(cv, ck);
            else if (ck == "offset") ch.offset = rd.real(cv, ck);
            else rd.fail(ck_node, "unknown key '" + ck + "' in column '" + role + "' (accepted: column, scale, offset)");
          }
        if (ch.column.empty()) rd.fail(spec, "column '" + role + "' names no column");
        if (role == "t") {
          job.data.time_column = ch.column;
          job.data.time_scale = ch.scale;
        } else {
          job.data.channels[role] = ch;
        }
      }
    } else if (k == "from") job.data.t_begin = rd.real(v, k);
    else if (k == "to") job.data.t_end = rd.real(v, k);
    else if (k == "resample") {
      job.data.resample_s = rd.real(v, k);
      if (!(job.data.resample_s > 0.0)) rd.fail(v, "'resample' must be a period > 0 s (e.g. 0.001); leave it out to keep the log's own step");
    } else if (k == "lowpass") {
      job.data.lowpass_hz = rd.real(v, k);
      if (!(job.data.lowpass_hz > 0.0)) rd.fail(v, "'lowpass' must be a cutoff > 0 Hz; leave it out for no filter");
    } else if (k == "min_fit") {
      job.min_fit = rd.real(v, k);
      if (!(job.min_fit <= 100.0)) rd.fail(v, "'min_fit' is a fit % of at most 100");
    }
    else if (k == "validation") job.env.control.validation = job.ham.control.validation = rd.real(v, k);
    else if (k == "knots") job.env.stiffness_knots = rd.integer(v, k);
    else if (k == "bilateral") job.env.unilateral = !rd.flag(v, k);
    else if (k == "sg_window") job.env.sg_window = rd.integer(v, k);
    else if (k == "contact_threshold") job.env.contact_threshold_n = rd.real(v, k);
    else if (k == "fix" || k == "init") {
      auto& env_m = k == "fix" ? job.env.fixed : job.env.init;
      auto& ham_m = k == "fix" ? job.ham.fixed : job.ham.init;
      for (const auto& [name, name_key, val] : rd.entries(v, "'" + k + "'")) env_m[name] = ham_m[name] = rd.real(val, name);
    } else if (k == "loss") job.env.control.loss = job.ham.control.loss = rd.text(v, k, {"none", "huber", "cauchy", "soft_l1"});
    else if (k == "loss_scale") job.env.control.loss_scale = job.ham.control.loss_scale = rd.real(v, k);
    else if (k == "max_iterations") job.env.control.max_iterations = job.ham.control.max_iterations = rd.integer(v, k);
    else if (k == "normalise")
      job.ham.normalisation = rd.text(v, k, {"alpha2", "mass"}) == "mass" ? Normalisation::mass : Normalisation::alpha2;
    else if (k == "length_unit") job.ham.length_unit = job.target.length_unit = rd.text(v, k, {"m", "mm"});
    else if (k == "segment") job.ham.segment_samples = rd.integer(v, k);
    else if (k == "continuity") job.ham.continuity_weight = rd.real(v, k);
    else if (k == "out") job.out_dir = rel(rd.text(v, k));
    else if (k == "block") job.target.block = rd.text(v, k);
    else if (k == "lever") job.target.lever_m = rd.real(v, k);
    else if (k == "axis") job.target.axis = rd.text(v, k, {"x", "y"}) == "y" ? 1 : 0;
    else if (k == "plots") job.plots = rd.flag(v, k);
    else if (k == "progress") {
      job.progress_auto = false;
      job.env.control.progress = job.ham.control.progress = rd.flag(v, k);
    } else
      rd.fail(key, "unknown key '" + k +
                       "' (accepted: model, files, columns, from, to, resample, lowpass, validation, knots, bilateral, "
                       "sg_window, contact_threshold, fix, init, loss, loss_scale, max_iterations, normalise, "
                       "length_unit, segment, continuity, out, block, lever, axis, plots, progress, min_fit)");
  }
}

void finish_job(Job& job) {
  const bool ham = job.model == "hammerstein";
  if (job.target.block.empty()) job.target.block = ham ? "imp" : "servo";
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
