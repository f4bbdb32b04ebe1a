// One browser's WebSocket. In: {"op": "subscribe", "signals": [...]}, {"op": "set",
// "id": .., "blocks": {...}}, {"op": "swap", "id": .., "block", "type", "params"}. Out:
// {"type": "info", ...} once, then frames {"type": "frame", "rows": {tick, v}, "events",
// "timing", "dropped"} at most one per 1/60 s, and {"type": "answer", "id", ...} to a set
// or swap (the control socket's answer), {"type": "error", "error"} to a bad message.
#include <algorithm>

#include "server_detail.hpp"

namespace pneuma::live {

void WsSession::run(http::request<http::string_body> req) {
  beast::get_lowest_layer(ws_).expires_never();
  ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
  ws_.read_message_max(Server::kMaxMessage);
  ws_.async_accept(req, [self = shared_from_this()](beast::error_code ec) {
    if (ec) return;
    self->open_ = true;
    ++self->srv_.clients;
    self->srv_.sessions.push_back(self);
    Json hello = self->srv_.hub.info;
    hello["type"] = "info";
    hello["control"] = self->srv_.opts.control;
    hello["limits"] = {{"signals", Server::kMaxSignals}, {"frames_per_s", 60}, {"queued_frames", Server::kMaxQueued}};
    self->send(std::make_shared<const std::string>(json_text(hello)), true);
    self->read();
  });
}

void WsSession::read() {
  reading_ = true;
  ws_.async_read(in_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
    self->reading_ = false;
    if (ec) {
      if (self->open_) --self->srv_.clients;
      self->open_ = false;
      return;
    }
    const std::string text = beast::buffers_to_string(self->in_.data());
    self->in_.consume(self->in_.size());
    self->on_message(text);
    self->read_more();
  });
}

void WsSession::read_more() {
  if (open_ && !reading_ && !awaiting_ && musts_ < Server::kMaxQueued) read();
}

void WsSession::answered(std::shared_ptr<const std::string> text) {
  awaiting_ = false;
  send(std::move(text), true);
  read_more();
}

WsMessage parse_ws_message(const std::string& text, const std::vector<std::string>& columns) {
  WsMessage out;
  auto error = [&](std::string why) {
    out.kind = WsMessage::Kind::error;
    out.error = std::move(why);
    return out;
  };
  Json m;
  try {
    m = parse_json(text, {.bytes = Server::kMaxMessage}, "the message");
  } catch (const std::runtime_error& e) {
    return error(std::string(e.what()) + "; a message is a JSON object with \"op\"");
  }
  if (!m.is_object() || !m.contains("op") || !m["op"].is_string()) return error("a message is a JSON object with \"op\"");
  const std::string op = m["op"];
  if (op == "subscribe") {
    if (!m.contains("signals") || !m["signals"].is_array()) return error("subscribe: \"signals\" is an array of names");
    if (m["signals"].size() > Server::kMaxSignals)
      return error("subscribe: at most " + std::to_string(Server::kMaxSignals) + " signals");
    for (const auto& sig : m["signals"]) {
      const std::string name = sig.is_string() ? sig.get<std::string>() : sig.dump();
      const auto it = std::find(columns.begin(), columns.end(), name);
      if (it == columns.end()) return error("subscribe: no signal '" + name + "'");
      out.cols.push_back(static_cast<int>(it - columns.begin()));
      out.names.push_back(name);
    }
    out.kind = WsMessage::Kind::subscribe;
    out.sub = m.contains("sub") ? m["sub"] : Json();
    return out;
  }
  if (op == "set" || op == "swap") {
    out.kind = WsMessage::Kind::control;
    out.id = m.contains("id") ? m["id"] : Json();
    out.request = {{"op", op}};  // only the keys the control socket takes
    for (const char* k : {"blocks", "block", "type", "params", "library"})
      if (m.contains(k)) out.request[k] = m[k];
    return out;
  }
  return error("unknown op '" + op + "'");
}

void WsSession::on_message(const std::string& text) {
  WsMessage m = parse_ws_message(text, srv_.hub.columns());
  if (m.kind == WsMessage::Kind::error) {
    send(std::make_shared<const std::string>(json_text(Json{{"type", "error"}, {"error", m.error}})), true);
    return;
  }
  if (m.kind == WsMessage::Kind::subscribe) {
    cols_ = std::move(m.cols);
    names_ = std::move(m.names);
    subscription_ = std::move(m.sub);
    row_next_ = 0;  // the rows still in the ring come first
    return;
  }
  auto refuse = [&](const std::string& why) {
    send(std::make_shared<const std::string>(json_text(Json{{"type", "answer"}, {"id", m.id}, {"ok", false}, {"error", why}})),
         true);
  };
  if (!srv_.opts.control)
    return refuse(srv_.opts.control_socket.empty() && srv_.hub.info.value("mode", "") == "view"
                      ? "a recorded log cannot be set or swapped"
                      : "this run was started without --live-control: the page may watch, not set or swap");
  if (srv_.control_busy.exchange(true)) return refuse("another page's set or swap is in progress");
  awaiting_ = true;  // this page's next message is read once the answer has come
  srv_.control(shared_from_this(), std::move(m.id), std::move(m.request));
}

void WsSession::frame(bool with_timing) {
  if (!open_) return;
  Json f = {{"type", "frame"}};
  bool any = false;
  if (!cols_.empty() && srv_.hub.next_seq() > row_next_) {
    Json rows;
    row_next_ = srv_.hub.rows_since(row_next_, srv_.opts.rows_per_frame, cols_, rows);
    rows["signals"] = names_;
    rows["sub"] = subscription_;  // frames queued before a new subscription are told apart
    f["rows"] = std::move(rows);
    any = true;
  }
  if (event_next_ < srv_.events.size()) {
    f["events"] = Json(srv_.events.begin() + static_cast<std::ptrdiff_t>(event_next_), srv_.events.end());
    any = true;
  }
  if (with_timing) {
    if (srv_.hub.has_timing()) f["timing"] = srv_.hub.timing_json();
    f["status"] = {{"tick", srv_.hub.last_tick()},
                   {"rows_overwritten", srv_.hub.overwritten()},
                   {"clients", srv_.clients.load()},
                   {"frames_dropped_all", srv_.frames_dropped.load()}};
    any = true;
  }
  if (!any) return;
  f["dropped"] = dropped_;
  // a dropped frame's rows are lost (counted); its events come again in the next one
  if (send(std::make_shared<const std::string>(json_text(f)))) event_next_ = srv_.events.size();
}

bool WsSession::send(std::shared_ptr<const std::string> text, bool must) {
  // musts_ is bounded by read_more(), which reads no message while kMaxQueued wait
  if (!must && out_.size() - musts_ >= Server::kMaxQueued) {
    ++dropped_;
    ++srv_.frames_dropped;
    return false;
  }
  out_.push_back({std::move(text), must});
  if (must) ++musts_;
  if (!writing_) write_next();
  return true;
}

void WsSession::write_next() {
  if (out_.empty() || !open_) {
    writing_ = false;
    return;
  }
  writing_ = true;
  ws_.text(true);
  ws_.async_write(net::buffer(*out_.front().text), [self = shared_from_this()](beast::error_code ec, std::size_t) {
    if (self->out_.front().must) --self->musts_;
    self->out_.pop_front();
    if (ec) {
      self->writing_ = false;
      self->out_.clear();
      self->musts_ = 0;
      return;
    }
    ++self->srv_.frames_sent;
    self->write_next();
    self->read_more();
  });
}

}  // namespace pneuma::live
