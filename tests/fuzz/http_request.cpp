// Fuzz target: the live page's HTTP requests (tools/live/server.cpp). An input is the bytes
// a client sends on one connection, read by Boost.Beast's parser with the server's limits,
// then answered by Server::Impl::reply_to (a file, a refusal, or the upgrade) or, when it
// cannot be read, by reply_to_unreadable (431, 413, 400). "%TOKEN%" and "%HOST%" in an input
// become the server's token and address, so that seeds reach past the token and Host checks.
// Besides crashes and undefined behaviour, the harness checks what must hold whatever the
// bytes: nothing is served, and no WebSocket opened, without the right token, the right Host
// and (for the WebSocket) the page's Origin; a refusal says why.
#include <boost/beast/http.hpp>
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "pneuma/live/live_run.hpp"
#include "server_detail.hpp"

namespace {

using pneuma::fuzz::finding;
namespace http = boost::beast::http;

pneuma::live::Server::Impl& server() {
  static pneuma::live::Hub hub({"a", "b"}, 16);
  static pneuma::live::Server::Impl* impl = [] {
    pneuma::live::ServerOptions o;
    o.www_dir = pneuma::live::www_dir();
    o.chart_js = o.www_dir + "/app.js";  // any file: the page's script stands in for Chart.js
    return new pneuma::live::Server::Impl(hub, o);  // bound once, for the process
  }();
  return *impl;
}

void replace_all(std::string& s, const std::string& from, const std::string& to) {
  for (std::size_t at = 0; (at = s.find(from, at)) != std::string::npos; at += to.size()) s.replace(at, from.size(), to);
}

std::string header(const http::request<http::string_body>& r, http::field f) {
  const auto it = r.find(f);
  return it == r.end() ? std::string() : std::string(it->value());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto& srv = server();
  const std::string host = srv.hosts().front();
  std::string bytes(reinterpret_cast<const char*>(data), size);
  replace_all(bytes, "%TOKEN%", srv.token);
  replace_all(bytes, "%HOST%", host);
  http::request_parser<http::string_body> parser;
  parser.header_limit(pneuma::live::Server::kMaxHeader);
  parser.body_limit(pneuma::live::Server::kMaxBody);
  boost::beast::error_code ec;
  std::size_t used = 0;
  while (!ec && used < bytes.size() && !parser.is_done()) {
    const std::size_t n = parser.put(boost::asio::buffer(bytes.data() + used, bytes.size() - used), ec);
    if (ec == http::error::need_more) {  // the rest of the connection is all there is
      ec = {};
      if (n == 0) break;
    }
    used += n;
  }
  if (!ec && !parser.is_done()) parser.put_eof(ec);
  if (ec) {
    const auto r = pneuma::live::Server::Impl::reply_to_unreadable(ec);
    if (r && (r->body.empty() || static_cast<int>(r->status) < 400))
      finding("an unreadable request (" + ec.message() + ") answered " + std::to_string(static_cast<int>(r->status)) +
              " without a reason");
    return 0;
  }
  if (!parser.is_done()) return 0;
  const auto req = parser.release();
  const auto r = srv.reply_to(req);
  const int st = static_cast<int>(r.status);
  const std::string target(req.target());
  const bool token_given = target.find("token=" + srv.token) != std::string::npos;
  if (st < 400) {
    if (!token_given) finding("answered " + std::to_string(st) + " to '" + target + "' without the token");
    if (header(req, http::field::host) != host && header(req, http::field::host) != "localhost:" + std::to_string(srv.port))
      finding("answered " + std::to_string(st) + " to a request for Host '" + header(req, http::field::host) + "'");
    const std::string origin = header(req, http::field::origin);
    if (r.upgrade && origin != "http://" + header(req, http::field::host))
      finding("a WebSocket opened from Origin '" + origin + "'");
    if (r.upgrade && target.substr(0, 4) != "/ws?") finding("a WebSocket opened at '" + target + "'");
  } else if (r.body.empty()) {
    finding("refused " + std::to_string(st) + " without a reason");
  }
  return 0;
}
