// ATI Net F/T over UDP RDT (port 49152): the request is 8 bytes big-endian
//   uint16 0x1234 | uint16 command | uint32 sample count (0 = endless)
// commands 0x0002 start real-time streaming, 0x0000 stop, 0x0042 set the software bias;
// each record is 36 bytes big-endian
//   uint32 rdt_sequence | uint32 ft_sequence | uint32 status | int32 Fx Fy Fz Tx Ty Tz (counts)
// wrench = counts / counts_per_force (N) or / counts_per_torque (N·m), as the box's
// configuration page gives them. Records of another size are counted and dropped; a
// record whose rdt_sequence is not newer than the last one is counted as reordered and
// dropped; gaps are counted as lost. The streaming request is repeated while no record
// arrives for `restart_s` (a lost request, a rebooted box). Runs on its own thread.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>

#include "pneuma/spsc_queue.hpp"

namespace pneuma::rig {

struct FtSample {
  double wrench[6] = {};
  std::uint32_t rdt_sequence = 0, status = 0;
};

struct NetFtOptions {
  std::string address = "192.168.1.1";
  unsigned short port = 49152;
  double counts_per_force = 1e6, counts_per_torque = 1e6;
  bool bias = true;  ///< send the bias command before streaming
  double restart_s = 0.1;
};

struct NetFtCounters {
  std::atomic<std::int64_t> records{0}, lost{0}, reordered{0}, bad_size{0}, requests{0};
};

/// Encodes an RDT request into 8 bytes.
void rdt_request(std::uint8_t (&out)[8], std::uint16_t command, std::uint32_t count);
/// Decodes a 36-byte record; false for any other size.
bool rdt_record(const std::uint8_t* data, std::size_t n, const NetFtOptions& o, FtSample& s);

class NetFtLink {
 public:
  explicit NetFtLink(NetFtOptions opts, std::size_t queue = 64);
  ~NetFtLink();
  NetFtLink(const NetFtLink&) = delete;
  NetFtLink& operator=(const NetFtLink&) = delete;
  /// Throws std::runtime_error when the address is not an IP address.
  void start();
  void stop();  ///< sends the stop command
  SpscQueue<FtSample>& samples() { return samples_; }
  const NetFtCounters& counters() const { return counters_; }

 private:
  struct Io;
  NetFtOptions opts_;
  SpscQueue<FtSample> samples_;
  NetFtCounters counters_;
  std::unique_ptr<Io> io_;
  std::thread thread_;
};

}  // namespace pneuma::rig
