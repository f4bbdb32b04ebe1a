// The control server's requests (control_server.hpp): JSON in, checked field by field;
// swaps prepared here and committed by the stepping thread; JSON answers.
#include <stdexcept>

#include "control_server_detail.hpp"
#include "pneuma/base/text.hpp"

namespace pneuma {

using Clock = std::chrono::steady_clock;

namespace {

// A parameter value as the events file and the answer show it: YAML flow text.
std::string flow(const YNode& n) {
  switch (n.type) {
    case YNode::Type::null: return "~";
    case YNode::Type::scalar: return n.scalar;
    case YNode::Type::sequence: {
      std::vector<std::string> items;
      for (const auto& e : n.seq) items.push_back(flow(e));
      return "[" + join(items) + "]";
    }
    case YNode::Type::map: {
      std::vector<std::string> items;
      for (const auto& [k, v] : n.map) items.push_back(k.scalar + ": " + flow(v));
      return "{" + join(items) + "}";
    }
  }
  return "";
}

// A request's fields, checked: what is wrong is said in words a user can act on.
const Json& member(const Json& req, const char* key, bool (Json::*is)() const noexcept, const char* what) {
  static const Json none;
  const auto it = req.find(key);
  if (it == req.end()) return none;
  if (!((*it).*is)()) throw std::runtime_error(std::string("'") + key + "' must be " + what);
  return *it;
}

const char* kExpected = R"(expected one JSON object per line: {"op": "status"}, {"op": "swap", "block": B, "type": T, )"
                        R"("params": {...}}, or {"op": "set", "blocks": {B: {PARAM: VALUE, ...}, ...}})";

// A parameter map of a request: a value given as null would merge as "remove the key"
// and silently restore the default, so it is refused.
YNode params_of(const Json& j, const std::string& block) {
  YNode m = json_to_yaml(j, {"<request>", 1, 1});
  for (const auto& [k, v] : m.map)
    if (v.is_null())
      throw std::runtime_error("'" + block + "." + k.scalar + "' gives no value; give one (e.g. \"" + k.scalar +
                               "\": 2)");
  return m;
}

}  // namespace

ControlRequest parse_control_request(std::string_view line) {
  Json req;
  try {
    req = parse_json(line, {.bytes = ControlServer::kMaxLine}, "the request");
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string(e.what()) + "; " + kExpected);
  }
  if (!req.is_object() || !req.contains("op") || !req["op"].is_string())
    throw std::runtime_error(std::string("the request has no \"op\"; ") + kExpected);
  ControlRequest out;
  out.op = req["op"].get<std::string>();
  if (out.op == "status") return out;
  if (out.op != "swap" && out.op != "set") throw std::runtime_error("unknown op '" + out.op + "'; " + kExpected);
  if (out.op == "swap") {
    const Json& block = member(req, "block", &Json::is_string, "a block name");
    if (block.is_null()) throw std::runtime_error("a swap names its \"block\"");
    ControlChange ch{block.get<std::string>(), "", "", {}};
    if (const Json& t = member(req, "type", &Json::is_string, "LIB.TYPE or \"-\""); t.is_string() && t != "-")
      ch.type = t.get<std::string>();
    if (const Json& l = member(req, "library", &Json::is_string, "a path"); l.is_string()) ch.library = l.get<std::string>();
    ch.params = params_of(member(req, "params", &Json::is_object, "an object of PARAM: VALUE"), ch.block);
    ch.params.type = YNode::Type::map;
    out.changes.push_back(std::move(ch));
    return out;
  }
  const Json& blocks = member(req, "blocks", &Json::is_object, "an object of BLOCK: {PARAM: VALUE, ...}");
  if (blocks.empty())
    throw std::runtime_error("a set names at least one block: {\"blocks\": {\"BLOCK\": {\"PARAM\": VALUE}}}");
  for (const auto& [name, params] : blocks.items()) {
    if (!params.is_object() || params.empty())
      throw std::runtime_error("set: the parameters of '" + name + "' must be a non-empty object of PARAM: VALUE");
    out.changes.push_back({name, "", "", params_of(params, name)});
  }
  return out;
}

void ControlServer::request(Client& c, const std::string& line) {
  c.state = Client::State::waiting;
  try {
    ControlRequest req = parse_control_request(line);
    if (req.op == "status") {
      if (in_flight_) c.wants_status = true;  // answered once the swap is through
      else reply(c, json_text(status()));
      return;
    }
    if (in_flight_) return reply_error(c, "another swap is pending");
    start_swaps(c, req.op == "set" ? "set" : "swap", std::move(req.changes));
  } catch (const std::exception& e) {
    reply_error(c, e.what());
  }
}

void ControlServer::start_swaps(Client& c, const char* kind, std::vector<Change> changes) {
  auto f = std::make_unique<InFlight>();
  f->requested = ticks.load();
  f->kind = kind;
  for (const auto& ch : changes) {
    Diagnostics d;
    std::unique_ptr<SwapPlan> plan = g_.prepare_swap(ch.block, ch.type, ch.params, ch.library, {"<request>", 1, 1}, d);
    if (!plan) {
      for (auto& p : f->plans) g_.retire(std::move(p));
      return reply_error(c, d.list().front().message);
    }
    for (const auto& other : f->plans)
      if (other->block_index == plan->block_index) {
        g_.retire(std::move(plan));
        for (auto& p : f->plans) g_.retire(std::move(p));
        return reply_error(c, "block '" + ch.block + "' is named twice in one request");
      }
    f->batch.plans.push_back(plan.get());
    f->plans.push_back(std::move(plan));
  }
  f->changes = std::move(changes);
  if (!to_rt_.try_push(&f->batch)) {
    for (auto& p : f->plans) g_.retire(std::move(p));
    return reply_error(c, "another swap is pending");
  }
  f->client = &c;
  // a paced run commits at its next tick boundary: allow two ticks beyond two seconds
  f->deadline = Clock::now() + std::chrono::milliseconds(2000) + std::chrono::nanoseconds(2 * g_.tick_ns());
  in_flight_ = std::move(f);
}

// The in-flight request, once the stepping thread committed it (or refused it), or given
// up on after its deadline (or when the run ends) if the stepping thread has not taken it.
void ControlServer::poll_swap(bool stopping) {
  while (in_flight_) {
    InFlight& f = *in_flight_;
    Json answer;
    if (f.batch.done.load(std::memory_order_acquire)) {
      Json made = Json::array();
      std::int64_t at = -1;
      std::string refused;
      for (std::size_t i = 0; i < f.plans.size(); ++i) {
        SwapPlan& p = *f.plans[i];
        const Change& ch = f.changes[i];
        if (p.committed_tick.load() < 0) {
          if (refused.empty())
            refused = p.refused.load() ? "a block reports a safety trip, or '" + ch.block + "' refused the handover"
                                       : "an earlier change of this request was refused";
          continue;
        }
        at = p.committed_tick.load();
        std::string text;
        Json params = Json::object();
        for (const auto& [k, v] : ch.params.map) {
          text += " " + k.scalar + "=" + flow(v);
          params[k.scalar] = yaml_to_json(v);
        }
        const Event e{at, f.kind, ch.block, "from " + p.from + " to " + p.to + text};
        {
          std::lock_guard<std::mutex> lock(events_mutex_);
          events_.push_back(e);
        }
        if (log_) log_->record(e);
        made.push_back({{"block", ch.block}, {"from", p.from}, {"to", p.to}, {"params", params}});
      }
      if (made.empty())
        answer = {{"ok", false},
                  {"error", "refused: a block reports a safety trip (the running block stays); reset the trip first"}};
      else if (!refused.empty())
        answer = {{"ok", false}, {"error", "only part of the request was made: " + refused}, {"changes", made}};
      else
        answer = {{"ok", true}, {"op", f.kind}, {"tick", at}, {"requested_tick", f.requested},
                  {"ticks_later", at - f.requested}, {"changes", made}};
      for (auto& p : f.plans) g_.retire(std::move(p));
    } else if (stopping || Clock::now() > f.deadline) {
      int expected = 0;
      if (!f.batch.claim.compare_exchange_strong(expected, 2, std::memory_order_acq_rel)) {
        if (!stopping) return;  // the stepping thread has it: its result comes next
        continue;
      }
      answer = {{"ok", false},
                {"error", stopping ? "the run ended before the swap was made"
                                   : "the graph is not running (no tick boundary within 2 s); nothing was changed"}};
      Client* c = f.client;
      abandoned_.push_back(std::move(in_flight_));  // it may still sit in the queue
      if (c != nullptr) reply(*c, json_text(answer));
      continue;
    } else {
      return;
    }
    Client* c = f.client;
    in_flight_.reset();
    if (c != nullptr) reply(*c, json_text(answer));
  }
}

void ControlServer::warm(const Batch& b) noexcept {
  for (SwapPlan* p : b.plans) warm_swap(*p);
}

// In order; the first refusal (a safety trip, a handover that threw) ends the batch.
void ControlServer::commit(Batch& b) noexcept {
  for (SwapPlan* p : b.plans)
    if (!g_.commit_swap(*p)) break;
  b.done.store(true, std::memory_order_release);
}

Json ControlServer::status() const {
  const std::int64_t n = ticks.load();
  Json blocks = Json::array();
  for (int b : g_.schedule()) {
    const auto& inst = g_.blocks()[static_cast<std::size_t>(b)];
    Json j = {{"name", inst.name}, {"type", inst.type}};
    if (inst.library) {
      j["library"] = inst.library->name();
      j["version"] = inst.library->version();
    }
    j["period_s"] = static_cast<double>(inst.period_ticks * g_.tick_ns()) / 1e9;  // divided: the double nearest
    j["tripped"] = inst.block && inst.block->tripped();
    blocks.push_back(std::move(j));
  }
  return {{"ok", true},
          {"tick", n},
          {"t_s", static_cast<double>(n * g_.tick_ns()) / 1e9},
          {"tick_s", static_cast<double>(g_.tick_ns()) / 1e9},
          {"overruns", overruns.load()},
          {"skipped", skipped.load()},
          {"wake_latency_us", {{"last", static_cast<double>(last_wake_ns.load()) / 1e3},
                               {"max", static_cast<double>(max_wake_ns.load()) / 1e3}}},
          {"control_socket", {{"over_budget", counts_.over_budget.load()}, {"accept_pauses", counts_.pauses.load()}}},
          {"blocks", std::move(blocks)}};
}

}  // namespace pneuma
