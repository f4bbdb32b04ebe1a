// SerialLink: Boost.Asio serial port on one io_context thread (every handler runs there).
#include "rig/serial_link.hpp"

#include <array>
#include <utility>  // before Asio: Boost 1.74 awaitable.hpp uses std::exchange without it

#include <boost/asio.hpp>
#include <chrono>

namespace pneuma::rig {

namespace asio = boost::asio;
using Clock = std::chrono::steady_clock;

struct SerialLink::Io {
  SerialLink& link;
  asio::io_context ctx;
  asio::serial_port port{ctx};
  asio::steady_timer poll{ctx}, retry{ctx};
  std::array<std::uint8_t, 256> rx{};
  std::array<std::uint8_t, RIG_MAX_FRAME> tx{};
  rig_parser parser{};
  std::array<Clock::time_point, 256> sent_at{};
  std::uint8_t next_seq = 0, last_answered = 0;
  bool answered_any = false, writing = false, have_pending = false;
  Command pending{};

  explicit Io(SerialLink& l) : link(l) {}

  void open() {
    boost::system::error_code ec;
    port.open(link.opts_.port, ec);
    if (!ec) {
      using sp = asio::serial_port_base;
      port.set_option(sp::baud_rate(link.opts_.baud), ec);
      if (ec) ec.clear();  // a pty accepts any rate; a real port refusing 1 Mbaud fails below
      port.set_option(sp::character_size(8), ec);
      port.set_option(sp::parity(sp::parity::none), ec);
      port.set_option(sp::stop_bits(sp::stop_bits::one), ec);
      port.set_option(sp::flow_control(sp::flow_control::none), ec);
    }
    if (ec) {
      if (port.is_open()) port.close(ec);
      retry.expires_after(std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(link.opts_.reconnect_s)));
      retry.async_wait([this](const boost::system::error_code& e) {
        if (!e) open();
      });
      return;
    }
    rig_parser_init(&parser);
    answered_any = false;
    writing = false;
    link.counters_.connected.store(true);
    link.counters_.connects.fetch_add(1);
    const std::size_t n = rig_encode_config(tx.data(), tx.size(), next_seq, &link.opts_.config);
    sent_at[next_seq++] = Clock::now();
    write(n);
    read();
  }

  void drop_connection() {
    boost::system::error_code ec;
    port.close(ec);
    link.counters_.connected.store(false);
    link.counters_.config_ok.store(false);
    writing = false;
    retry.expires_after(std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(link.opts_.reconnect_s)));
    retry.async_wait([this](const boost::system::error_code& e) {
      if (!e) open();
    });
  }

  void read() {
    port.async_read_some(asio::buffer(rx), [this](const boost::system::error_code& ec, std::size_t n) {
      if (ec) {
        if (ec != asio::error::operation_aborted) drop_connection();
        return;
      }
      for (std::size_t i = 0; i < n; ++i)
        for (rig_event e = rig_parser_feed(&parser, rx[i]); e != RIG_EV_NONE; e = rig_parser_next(&parser)) on_event(e);
      read();
    });
  }

  void on_event(rig_event e) {
    auto& c = link.counters_;
    if (e == RIG_EV_CRC) c.crc_errors.fetch_add(1, std::memory_order_relaxed);
    if (e == RIG_EV_HEADER) c.header_errors.fetch_add(1, std::memory_order_relaxed);
    Sample s;
    if (e != RIG_EV_FRAME || rig_decode_status(&parser.frame, &s.status) != 0) return;
    s.seq = parser.frame.seq;
    s.rtt_s = std::chrono::duration<double>(Clock::now() - sent_at[s.seq]).count();
    if (answered_any) {
      const auto gap = static_cast<std::uint8_t>(s.seq - last_answered - 1);
      if (gap < 128) c.lost.fetch_add(gap, std::memory_order_relaxed);  // else a late or duplicate status
    }
    answered_any = true;
    last_answered = s.seq;
    if (s.status.flags & RIG_F_CONFIG) c.config_ok.store(true);
    c.received.fetch_add(1, std::memory_order_relaxed);
    link.samples_.try_push(s);
  }

  void write(std::size_t n) {
    writing = true;
    asio::async_write(port, asio::buffer(tx.data(), n), [this](const boost::system::error_code& ec, std::size_t) {
      writing = false;
      if (ec && ec != asio::error::operation_aborted) drop_connection();
    });
  }

  void tick() {
    Command c;
    while (link.commands_.try_pop(c)) {
      if (have_pending) link.counters_.dropped.fetch_add(1, std::memory_order_relaxed);
      pending = c;
      have_pending = true;
    }
    if (have_pending && port.is_open() && link.counters_.connected.load() && !writing && may_send()) {
      const std::size_t n = pending.type == RIG_T_DUTY ? rig_encode_duty(tx.data(), tx.size(), next_seq, pending.duty)
                                                       : rig_encode_states(tx.data(), tx.size(), next_seq, pending.bits);
      sent_at[next_seq++] = Clock::now();
      have_pending = false;
      link.counters_.sent.fetch_add(1, std::memory_order_relaxed);
      write(n);
    }
    poll.expires_after(std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(link.opts_.poll_s)));
    poll.async_wait([this](const boost::system::error_code& e) {
      if (!e) tick();
    });
  }

  // At most kInFlight commands unanswered (a stalled PC or emulator must not flood the
  // firmware's 64-byte receive ring with a burst it cannot answer); an unanswered one
  // stops counting after kAnswerTimeout.
  static constexpr std::uint8_t kInFlight = 2;
  static constexpr auto kAnswerTimeout = std::chrono::milliseconds(5);
  bool may_send() const {
    const auto last = static_cast<std::uint8_t>(next_seq - 1);
    const std::uint8_t outstanding = answered_any ? static_cast<std::uint8_t>(last - last_answered) : 1;
    return outstanding < kInFlight || Clock::now() - sent_at[last] > kAnswerTimeout;
  }

  void shutdown() {
    boost::system::error_code ec;
    poll.cancel();
    retry.cancel();
    if (port.is_open() && link.counters_.connected.load()) {
      const std::size_t n = rig_encode_states(tx.data(), tx.size(), next_seq++, RIG_VENT_MASK);
      port.cancel(ec);
      asio::write(port, asio::buffer(tx.data(), n), ec);
    }
    port.close(ec);
    link.counters_.connected.store(false);
    ctx.stop();
  }
};

SerialLink::SerialLink(LinkOptions opts, std::size_t queue)
    : opts_(std::move(opts)), commands_(queue), samples_(queue) {}

SerialLink::~SerialLink() { stop(); }

void SerialLink::start() {
  if (thread_.joinable()) return;
  io_ = std::make_unique<Io>(*this);
  asio::post(io_->ctx, [this] {
    io_->open();
    io_->tick();
  });
  thread_ = std::thread([this] { io_->ctx.run(); });
}

void SerialLink::stop() {
  if (!thread_.joinable()) return;
  asio::post(io_->ctx, [this] { io_->shutdown(); });
  thread_.join();
  io_.reset();
}

}  // namespace pneuma::rig
