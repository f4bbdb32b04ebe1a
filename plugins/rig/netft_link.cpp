// NetFtLink: one Boost.Asio UDP socket on one io_context thread.
#include "rig/netft_link.hpp"

#include <array>
#include <utility>  // before Asio: Boost 1.74 awaitable.hpp uses std::exchange without it

#include <boost/asio.hpp>
#include <chrono>
#include <stdexcept>

namespace pneuma::rig {

namespace asio = boost::asio;
using udp = asio::ip::udp;
using Clock = std::chrono::steady_clock;

struct NetFtLink::Io {
  NetFtLink& link;
  asio::io_context ctx;
  udp::socket sock{ctx};
  udp::endpoint box, from;
  asio::steady_timer watch{ctx};
  std::array<std::uint8_t, 64> rx{};  // larger than a record: oversize packets are seen whole
  std::uint8_t req[8] = {};
  bool have_seq = false;
  std::uint32_t last_seq = 0;
  Clock::time_point last_record{};

  explicit Io(NetFtLink& l) : link(l) {}

  void send(std::uint16_t command) {
    rdt_request(req, command, 0);
    boost::system::error_code ec;
    sock.send_to(asio::buffer(req), box, 0, ec);
    link.counters_.requests.fetch_add(1, std::memory_order_relaxed);
  }

  void receive() {
    sock.async_receive_from(asio::buffer(rx), from, [this](const boost::system::error_code& ec, std::size_t n) {
      if (ec == asio::error::operation_aborted) return;
      if (!ec && from.address() == box.address()) on_packet(n);
      receive();
    });
  }

  void on_packet(std::size_t n) {
    auto& c = link.counters_;
    FtSample s;
    if (!rdt_record(rx.data(), n, link.opts_, s)) {
      c.bad_size.fetch_add(1, std::memory_order_relaxed);
      return;
    }
    if (have_seq) {
      const auto d = static_cast<std::int32_t>(s.rdt_sequence - last_seq);
      if (d <= 0) {
        c.reordered.fetch_add(1, std::memory_order_relaxed);
        return;
      }
      c.lost.fetch_add(d - 1, std::memory_order_relaxed);
    }
    have_seq = true;
    last_seq = s.rdt_sequence;
    last_record = Clock::now();
    c.records.fetch_add(1, std::memory_order_relaxed);
    link.samples_.try_push(s);
  }

  void check() {
    if (Clock::now() - last_record > std::chrono::duration<double>(link.opts_.restart_s)) send(0x0002);
    watch.expires_after(std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(link.opts_.restart_s)));
    watch.async_wait([this](const boost::system::error_code& e) {
      if (!e) check();
    });
  }
};

NetFtLink::NetFtLink(NetFtOptions opts, std::size_t queue) : opts_(std::move(opts)), samples_(queue) {}
NetFtLink::~NetFtLink() { stop(); }

void NetFtLink::start() {
  if (thread_.joinable()) return;
  io_ = std::make_unique<Io>(*this);
  boost::system::error_code ec;
  const auto addr = asio::ip::make_address(opts_.address, ec);
  if (ec) throw std::runtime_error("rig.ati_netft: '" + opts_.address + "' is not an IP address");
  io_->box = udp::endpoint(addr, opts_.port);
  io_->sock.open(addr.is_v4() ? udp::v4() : udp::v6());
  io_->sock.connect(io_->box, ec);  // only the box's datagrams; errors show as no data
  asio::post(io_->ctx, [this] {
    if (opts_.bias) io_->send(0x0042);
    io_->send(0x0002);
    io_->last_record = Clock::now();
    io_->receive();
    io_->check();
  });
  thread_ = std::thread([this] { io_->ctx.run(); });
}

void NetFtLink::stop() {
  if (!thread_.joinable()) return;
  asio::post(io_->ctx, [this] {
    io_->send(0x0000);
    boost::system::error_code ec;
    io_->watch.cancel();
    io_->sock.close(ec);
    io_->ctx.stop();
  });
  thread_.join();
  io_.reset();
}

}  // namespace pneuma::rig
