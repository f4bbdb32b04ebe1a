#include <sys/random.h>
#include <sys/socket.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "pneuma/services/control_server.hpp"
#include "server_detail.hpp"

namespace pneuma::live {

namespace {

std::string read_file(const std::string& path, const char* what) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  if (!in) throw std::runtime_error(std::string("cannot read ") + what + " '" + path + "'");
  return ss.str();
}

// Equal length and every byte compared, so that the time taken says nothing of the token.
bool same_token(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  unsigned char d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d |= static_cast<unsigned char>(a[i] ^ b[i]);
  return d == 0;
}

std::string query_value(std::string_view target, std::string_view key) {
  const auto q = target.find('?');
  if (q == std::string_view::npos) return "";
  std::string_view rest = target.substr(q + 1);
  while (!rest.empty()) {
    const auto amp = rest.find('&');
    const std::string_view kv = rest.substr(0, amp);
    if (kv.size() > key.size() && kv.substr(0, key.size()) == key && kv[key.size()] == '=')
      return std::string(kv.substr(key.size() + 1));
    if (amp == std::string_view::npos) break;
    rest = rest.substr(amp + 1);
  }
  return "";
}

// One HTTP connection: GETs of the page's files, or the upgrade to the WebSocket.
class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(Server::Impl& srv, tcp::socket&& s)
      : srv_(srv), stream_(std::move(s)), slot_(std::make_unique<ConnectionSlot>(srv.open)) {}
  void read() {
    parser_.emplace();
    parser_->header_limit(Server::kMaxHeader);
    parser_->body_limit(Server::kMaxBody);
    stream_.expires_after(std::chrono::seconds(10));
    http::async_read(stream_, buf_, *parser_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (!ec) return self->handle(self->parser_->release());
      // a request that cannot be read gets a status line saying why, then the connection closes
      if (auto r = Server::Impl::reply_to_unreadable(ec)) {
        ++self->srv_.refused;
        http::request<http::string_body> none;  // HTTP/1.1, not kept alive
        none.keep_alive(false);
        self->respond(none, r->status, std::move(r->body), r->mime);
      }
    });
  }

 private:
  void handle(http::request<http::string_body> req) {
    auto r = srv_.reply_to(req);
    if (r.upgrade) {
      if (srv_.clients.load() >= static_cast<std::uint64_t>(Server::kMaxClients))
        return respond(req, http::status::service_unavailable, "too many clients\n", "text/plain");
      std::make_shared<WsSession>(srv_, stream_.release_socket(), std::move(slot_))->run(std::move(req));
      return;
    }
    respond(req, r.status, std::move(r.body), r.mime);
  }

  void respond(const http::request<http::string_body>& req, http::status st, std::string body, const std::string& mime) {
    auto res = std::make_shared<http::response<http::string_body>>(st, req.version());
    res->set(http::field::server, "pneuma");
    res->set(http::field::content_type, mime);
    res->set(http::field::cache_control, "no-store");
    res->set("X-Content-Type-Options", "nosniff");
    res->set("Referrer-Policy", "no-referrer");  // the token stays out of any Referer
    res->set("Content-Security-Policy", "default-src 'self'; connect-src 'self' ws: ; img-src 'self' data:");
    res->body() = std::move(body);
    res->prepare_payload();
    res->keep_alive(st == http::status::ok && req.keep_alive());
    http::async_write(stream_, *res, [self = shared_from_this(), res](beast::error_code ec, std::size_t) {
      if (ec || !res->keep_alive()) {
        beast::error_code ignore;
        self->stream_.socket().shutdown(tcp::socket::shutdown_send, ignore);
        return;
      }
      self->read();
    });
  }

  Server::Impl& srv_;
  beast::tcp_stream stream_;
  beast::flat_buffer buf_;
  std::optional<http::request_parser<http::string_body>> parser_;
  std::unique_ptr<ConnectionSlot> slot_;  // moved to the WebSocket on an upgrade
};

}  // namespace

std::string random_token() {
  unsigned char b[16];
  std::size_t got = 0;
  while (got < sizeof b) {
    const ssize_t n = getrandom(b + got, sizeof b - got, 0);
    if (n < 0 && errno != EINTR) throw std::runtime_error(std::string("getrandom: ") + std::strerror(errno));
    if (n > 0) got += static_cast<std::size_t>(n);
  }
  static const char* hex = "0123456789abcdef";
  std::string t;
  for (unsigned char c : b) {
    t += hex[c >> 4];
    t += hex[c & 15];
  }
  return t;
}

Server::Impl::Impl(Hub& h, ServerOptions o) : hub(h), opts(std::move(o)), token(random_token()) {
  const std::string w = opts.www_dir + "/";
  files["/"] = {read_file(w + "index.html", "the live page"), "text/html; charset=utf-8"};
  files["/app.js"] = {read_file(w + "app.js", "the live page's script"), "text/javascript; charset=utf-8"};
  files["/style.css"] = {read_file(w + "style.css", "the live page's style"), "text/css; charset=utf-8"};
  std::ifstream probe(opts.chart_js);
  if (!probe)
    throw std::runtime_error("cannot read '" + opts.chart_js +
                             "': the live page plots with Debian's Chart.js (apt-get install libjs-chart.js)");
  files["/chart.js"] = {read_file(opts.chart_js, "Chart.js"), "text/javascript; charset=utf-8"};
  beast::error_code ec;
  const auto addr = net::ip::make_address(opts.address, ec);
  if (ec) throw std::runtime_error("--live: '" + opts.address + "' is not an IP address");
  const tcp::endpoint ep(addr, opts.port);
  acceptor.open(ep.protocol(), ec);
  if (!ec) acceptor.set_option(net::socket_base::reuse_address(true), ec);
  if (!ec) acceptor.bind(ep, ec);
  if (!ec) acceptor.listen(net::socket_base::max_listen_connections, ec);
  if (ec)
    throw std::runtime_error("--live: cannot listen on " + opts.address + ":" + std::to_string(opts.port) + ": " +
                             ec.message());
  port = acceptor.local_endpoint().port();
  budget = connection_budget(Server::kMaxConnections);
}

std::vector<std::string> Server::Impl::hosts() const {
  const std::string p = ":" + std::to_string(port);
  const std::string a = opts.address.find(':') != std::string::npos ? "[" + opts.address + "]" : opts.address;
  std::vector<std::string> h{a + p};
  if (net::ip::make_address(opts.address).is_loopback()) h.push_back("localhost" + p);
  return h;
}

http::status Server::Impl::check(const http::request<http::string_body>& req, bool ws, std::string& why) const {
  const std::string target(req.target());
  const std::string given = query_value(target, "token");
  if (given.empty()) {
    why = "401: this pneuma live page needs the token printed when the run started (?token=...)";
    return http::status::unauthorized;
  }
  if (!same_token(given, token)) {
    why = "403: wrong token";
    return http::status::forbidden;
  }
  const std::string host(req[http::field::host]);
  const auto hs = hosts();
  const bool any = net::ip::make_address(opts.address).is_unspecified();  // 0.0.0.0: any name of this machine
  if (!any && std::find(hs.begin(), hs.end(), host) == hs.end()) {
    why = "403: Host '" + host + "' is not the address this server listens on";
    return http::status::forbidden;
  }
  const auto origin = req.find(http::field::origin);
  if ((ws && origin == req.end()) || (origin != req.end() && std::string(origin->value()) != "http://" + host)) {
    why = "403: Origin '" + (origin == req.end() ? std::string() : std::string(origin->value())) +
          "' is not this page's (http://" + host + ")";
    return http::status::forbidden;
  }
  return http::status::ok;
}

Server::Impl::Reply Server::Impl::reply_to(const http::request<http::string_body>& req) {
  const bool upgrade = websocket::is_upgrade(req);
  std::string why;
  const http::status st = check(req, upgrade, why);
  if (st != http::status::ok) {
    ++refused;
    return {st, why + "\n"};
  }
  const std::string target(req.target());
  const std::string path = target.substr(0, target.find('?'));
  if (upgrade) {
    if (path != "/ws") return {http::status::not_found, "no WebSocket here\n"};
    return {http::status::switching_protocols, "", "", true};
  }
  if (req.method() != http::verb::get && req.method() != http::verb::head)
    return {http::status::method_not_allowed, "GET only\n"};
  const auto f = files.find(path);
  if (f == files.end()) return {http::status::not_found, "not found\n"};
  std::string body = f->second.body;
  if (path == "/") {  // the page names its files with the token, which it was asked with
    for (std::size_t at; (at = body.find("%TOKEN%")) != std::string::npos;) body.replace(at, 7, token);
  }
  return {http::status::ok, std::move(body), f->second.mime};
}

std::optional<Server::Impl::Reply> Server::Impl::reply_to_unreadable(beast::error_code ec) {
  if (ec == http::error::header_limit)
    return Reply{http::status::request_header_fields_too_large,
                 "431: the request's header is over " + std::to_string(Server::kMaxHeader) + " bytes\n"};
  if (ec == http::error::body_limit)
    return Reply{http::status::payload_too_large,
                 "413: the request's body is over " + std::to_string(Server::kMaxBody) + " bytes\n"};
  if (ec.category() == http::make_error_code(http::error::bad_target).category() && ec != http::error::end_of_stream &&
      ec != http::error::partial_message)
    return Reply{http::status::bad_request, "400: not an HTTP/1.1 request (" + ec.message() + ")\n"};
  return std::nullopt;  // the client went away or was too slow: nothing to answer
}

void Server::Impl::accept() {
  acceptor.async_accept(net::make_strand(ioc), [this](beast::error_code ec, tcp::socket s) {
    if (ec == net::error::operation_aborted) return;
    if (ec && accept_must_pause(ec.value())) {  // out of descriptors: serve the open ones, then try again
      ++counts.pauses;
      accept_timer.expires_after(kAcceptPause);
      accept_timer.async_wait([this](beast::error_code tec) {
        if (!tec) accept();
      });
      return;
    }
    if (!ec && open >= budget) {  // answered at once, before it costs a session
      ++counts.over_budget;
      static const std::string busy = [] {
        const std::string body = "too many connections\n";
        return "HTTP/1.1 503 Service Unavailable\r\nContent-Type: text/plain\r\nContent-Length: " +
               std::to_string(body.size()) + "\r\nConnection: close\r\n\r\n" + body;
      }();
      [[maybe_unused]] const auto n = ::send(s.native_handle(), busy.data(), busy.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
      beast::error_code ignore;
      s.close(ignore);
    } else if (!ec) {
      std::make_shared<HttpSession>(*this, std::move(s))->read();
    }
    accept();
  });
}

// One frame per client per 1/60 s: the page's "≤ 60 updates/s" is this timer.
void Server::Impl::on_frame() {
  frame_timer.expires_after(std::chrono::microseconds(16667));
  frame_timer.async_wait([this](beast::error_code ec) {
    if (ec) return;
    hub.drain_timing();
    if (frame_no % 6 == 0) {  // events: ten times a second
      std::size_t next = events_next;
      for (auto& e : hub.events_since(events_next, next)) events.push_back(std::move(e));
      events_next = next;
    }
    const bool timing = frame_no % 15 == 0;
    std::vector<std::weak_ptr<WsSession>> live;
    for (auto& w : sessions)
      if (auto s = w.lock()) {
        s->frame(timing);
        live.push_back(w);
      }
    sessions = std::move(live);
    ++frame_no;
    on_frame();
  });
}

void Server::Impl::control(std::shared_ptr<WsSession> s, Json id, Json request) {
  if (control_worker.joinable()) control_worker.join();  // the last one has finished (control_busy was false)
  control_worker = std::thread([this, s = std::move(s), id = std::move(id), request = std::move(request)] {
    Json answer = control_call(opts.control_socket, request, 5000);
    answer["type"] = "answer";
    answer["id"] = id;
    auto text = std::make_shared<const std::string>(json_text(answer));
    net::post(ioc, [this, s, text] {
      control_busy = false;
      s->answered(text);
    });
  });
}

Server::Server(Hub& hub, ServerOptions o) : impl_(std::make_unique<Impl>(hub, std::move(o))) {}

Server::~Server() { stop(); }

void Server::start() {
  impl_->accept();
  impl_->on_frame();
  impl_->thread = std::thread([this] { impl_->ioc.run(); });
}

void Server::stop() {
  if (!impl_->thread.joinable()) return;
  impl_->ioc.stop();
  impl_->thread.join();
  if (impl_->control_worker.joinable()) impl_->control_worker.join();
}

std::string Server::url() const {
  return "http://" + impl_->hosts().front() + "/?token=" + impl_->token;
}
const std::string& Server::token() const { return impl_->token; }
unsigned short Server::port() const { return impl_->port; }

ServerStats Server::stats() const {
  ServerStats s{impl_->frames_sent.load(), impl_->frames_dropped.load(), impl_->refused.load(), impl_->clients.load()};
  s.connections = static_cast<std::uint64_t>(impl_->open.load());
  s.over_budget = impl_->counts.over_budget.load();
  s.accept_pauses = impl_->counts.pauses.load();
  return s;
}

}  // namespace pneuma::live
