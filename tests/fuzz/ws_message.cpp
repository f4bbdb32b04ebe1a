// Fuzz target: the live page's WebSocket messages (tools/live/ws_session.cpp,
// parse_ws_message): subscribe, set and swap requests from a browser, read with the server's
// bounds. The frames around them are Boost.Beast's; what pneuma reads from them starts here.
// Besides crashes and undefined behaviour, the harness checks what must hold whatever the
// text: a subscription names at most kMaxSignals of the hub's columns, each the column it
// says; a set or swap passes on only the control socket's keys; an error says why.
#include <cstddef>
#include <cstdint>
#include <set>
#include <string>

#include "fuzz_support.hpp"
#include "server_detail.hpp"

using pneuma::fuzz::finding;
using pneuma::live::WsMessage;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::vector<std::string> columns = {"wave.y", "amp.y", "plan.theta[0]", "plan.theta[1]", "sup.tripped"};
  const std::string text(reinterpret_cast<const char*>(data), size);
  const WsMessage m = pneuma::live::parse_ws_message(text, columns);
  switch (m.kind) {
    case WsMessage::Kind::subscribe:
      if (m.cols.size() != m.names.size() || m.cols.size() > pneuma::live::Server::kMaxSignals)
        finding("a subscription of " + std::to_string(m.cols.size()) + " columns and " + std::to_string(m.names.size()) +
                " names");
      for (std::size_t i = 0; i < m.cols.size(); ++i)
        if (m.cols[i] < 0 || static_cast<std::size_t>(m.cols[i]) >= columns.size() || columns[m.cols[i]] != m.names[i])
          finding("subscribed '" + m.names[i] + "' as column " + std::to_string(m.cols[i]));
      break;
    case WsMessage::Kind::control: {
      static const std::set<std::string> keys = {"op", "blocks", "block", "type", "params", "library"};
      if (!m.request.is_object() || !m.request.contains("op") ||
          (m.request["op"] != "set" && m.request["op"] != "swap"))
        finding("a control request without op set or swap: " + m.request.dump());
      for (const auto& [k, v] : m.request.items())
        if (!keys.count(k)) finding("a control request passes on key '" + k + "'");
      break;
    }
    case WsMessage::Kind::error:
      if (m.error.empty()) finding("a message refused without a reason");
      break;
  }
  return 0;
}
