#include "cases.hpp"

#include <fnmatch.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "pneuma/core/graph.hpp"
#include "pneuma/core/logger.hpp"
#include "pneuma/core/runner.hpp"

namespace pneuma::reproduce {

namespace fs = std::filesystem;

namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out(1);
  for (char ch : s) {
    if (ch == sep) out.emplace_back();
    else out.back() += ch;
  }
  return out;
}

const PortInfo* input_of(const BlockInstance& b, const std::string& port) {
  for (const auto& p : b.inputs)
    if (p.name == port) return &p;
  return nullptr;
}

const BlockInstance* block_of_type(const Graph& g, const std::string& type) {
  for (const auto& b : g.blocks())
    if (b.type == type) return &b;
  return nullptr;
}

// Columns wanted from the graph, in this order (alpha last, optional).
enum Col { kForce, kContact, kPlan, kEnvX, kEnvZ, kTrip, kReason, kAlpha0 };

}  // namespace

bool parse_case_name(const std::string& stem, CaseId& out) {
  const auto parts = split(stem, '_');
  if (parts.size() != 3 && parts.size() != 4) return false;
  if (parts[0].size() != 5 || parts[0].rfind("fig", 0) != 0 || !std::isdigit(static_cast<unsigned char>(parts[0][3])) ||
      !std::isdigit(static_cast<unsigned char>(parts[0][4])))
    return false;
  if (parts[1] != "servo" && parts[1] != "wrist" && parts[1] != "wristmfac") return false;
  const std::string& ctrl = parts.back();
  if (ctrl != "conventional" && ctrl != "planned" && ctrl != "working" && ctrl != "paper") return false;
  out.name = stem;
  out.figure = parts[0];
  out.plant = parts[1];
  out.object = parts.size() == 4 ? parts[2] : "";
  out.controller = ctrl;
  return true;
}

std::vector<CaseId> discover_cases(const std::string& dir, const std::string& pattern) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw std::runtime_error("no case folder '" + dir + "' (pass --configs DIR)");
  std::vector<CaseId> out;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (!e.is_regular_file() || e.path().extension() != ".yaml") continue;
    CaseId id;
    const std::string stem = e.path().stem().string();
    if (!parse_case_name(stem, id)) continue;
    if (fnmatch(pattern.c_str(), stem.c_str(), 0) != 0) continue;
    id.file = e.path().string();
    out.push_back(std::move(id));
  }
  if (ec) throw std::runtime_error("cannot read '" + dir + "': " + ec.message());
  std::sort(out.begin(), out.end(), [](const CaseId& a, const CaseId& b) { return a.name < b.name; });
  return out;
}

CaseRun run_case(const CaseId& id, const LoadOptions& lo, double seconds) {
  CaseRun r;
  r.id = id;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    auto g = Graph::from_file(id.file, lo);
    const BlockInstance* imp = g->find_block("imp");
    const BlockInstance* plant = block_of_type(*g, "plant.servo");
    if (!plant) plant = block_of_type(*g, "plant.wrist");
    const BlockInstance* plan = block_of_type(*g, "trajectory.joint");
    if (!imp || !plant || !plan) throw std::runtime_error("the graph needs an 'imp' block, a plant and a trajectory.joint");
    const PortInfo* fsrc = input_of(*imp, "force");
    const PortInfo* fref = input_of(*imp, "force_ref");
    if (!fsrc || !fref || fref->src_block >= 0 || fsrc->src_block < 0)
      throw std::runtime_error("imp.force must be wired and imp.force_ref must be a constant");
    r.sig.force_ref = std::stod(fref->source);
    std::vector<std::string> names = {fsrc->source, plant->name + ".in_contact", plan->name + ".theta[1]",
                                      plant->name + ".x_env[0]", plant->name + ".x_env[2]"};
    const bool has_sup = g->find_block("sup") != nullptr;
    names.push_back(has_sup ? "sup.tripped" : plant->name + ".in_contact");  // placeholders keep the order
    names.push_back(has_sup ? "sup.reason" : plant->name + ".in_contact");
    bool has_alpha = false;
    for (const auto& p : imp->outputs) has_alpha = has_alpha || p.name == "alpha";
    if (has_alpha)
      for (int k = 0; k < 4; ++k) names.push_back("imp.alpha[" + std::to_string(k) + "]");
    RunOptions ro;
    for (const auto& nm : names) {
      std::string why;
      auto refs = g->signals(nm, why);
      if (!refs || refs->size() != 1) throw std::runtime_error("signal '" + nm + "': " + why);
      ro.columns.push_back(refs->front());
    }
    if (seconds > 0) r.duration_s = seconds;
    else if (g->spec().duration_ns) r.duration_s = static_cast<double>(*g->spec().duration_ns) * 1e-9;
    else throw std::runtime_error("the graph has no duration");
    ro.ticks = std::llround(r.duration_s / g->tick_s());
    MemorySink sink;
    ro.sink = &sink;
    const RunResult res = run_graph(*g, ro);
    r.faulted = res.faulted;
    r.fault = res.reason;
    auto& c = sink.columns;
    r.sig.t = std::move(sink.t);
    r.sig.force = std::move(c[kForce]);
    r.sig.in_contact = std::move(c[kContact]);
    r.sig.plan_theta = std::move(c[kPlan]);
    r.sig.env_theta.resize(r.sig.t.size());
    for (std::size_t i = 0; i < r.sig.t.size(); ++i) r.sig.env_theta[i] = std::atan2(c[kEnvX][i], c[kEnvZ][i]);
    if (has_sup) {
      r.sig.tripped = std::move(c[kTrip]);
      r.sig.trip_reason = std::move(c[kReason]);
    }
    if (has_alpha)
      for (int k = 0; k < 4; ++k) r.alpha[k] = std::move(c[kAlpha0 + k]);
    r.m = compute_metrics(r.sig);
  } catch (const GraphError& e) {
    for (const auto& d : e.diagnostics().list()) r.error += d.str() + "; ";
    if (r.error.empty()) r.error = e.what();
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace pneuma::reproduce
