// A pseudo-terminal in raw mode standing in for the Mega2560's USB serial port: the host
// opens slave_path() as it would /dev/ttyACM0, the device side reads and writes the
// master end. A descriptor of the slave is kept open, so the master never reads EIO
// while the host closes and reopens the port (reconnect).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace pneuma::rig {

class Pty {
 public:
  /// Throws std::runtime_error when no pseudo-terminal can be opened.
  Pty();
  ~Pty();
  Pty(const Pty&) = delete;
  Pty& operator=(const Pty&) = delete;

  /// The host's side, e.g. /dev/pts/3.
  const std::string& slave_path() const { return slave_path_; }
  /// Up to n bytes the host sent, without waiting: 0 when there are none.
  std::size_t read(std::uint8_t* buf, std::size_t n);
  /// Writes all of b to the host (the pty holds kilobytes); false if a write fails.
  bool write(std::span<const std::uint8_t> b);

 private:
  int master_ = -1, slave_keep_ = -1;
  std::string slave_path_;
};

}  // namespace pneuma::rig
