#include "rig/sim/pty.hpp"

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <cstdlib>
#include <stdexcept>

namespace pneuma::rig {

Pty::Pty() {
  master_ = posix_openpt(O_RDWR | O_NOCTTY);
  char name[128];
  if (master_ < 0 || grantpt(master_) != 0 || unlockpt(master_) != 0 || ptsname_r(master_, name, sizeof name) != 0) {
    if (master_ >= 0) ::close(master_);
    throw std::runtime_error("pty: cannot open a pseudo-terminal");
  }
  slave_path_ = name;
  // raw mode on the slave before the host opens it
  slave_keep_ = ::open(name, O_RDWR | O_NOCTTY);
  termios t{};
  if (slave_keep_ < 0 || tcgetattr(slave_keep_, &t) != 0) {
    if (slave_keep_ >= 0) ::close(slave_keep_);
    ::close(master_);
    throw std::runtime_error("pty: cannot open " + slave_path_);
  }
  cfmakeraw(&t);
  tcsetattr(slave_keep_, TCSANOW, &t);
  fcntl(master_, F_SETFL, fcntl(master_, F_GETFL) | O_NONBLOCK);
}

Pty::~Pty() {
  ::close(slave_keep_);
  ::close(master_);
}

std::size_t Pty::read(std::uint8_t* buf, std::size_t n) {
  const ssize_t got = ::read(master_, buf, n);
  return got > 0 ? static_cast<std::size_t>(got) : 0;
}

bool Pty::write(std::span<const std::uint8_t> b) {
  for (std::size_t off = 0; off < b.size();) {
    const ssize_t w = ::write(master_, b.data() + off, b.size() - off);
    if (w <= 0) return false;
    off += static_cast<std::size_t>(w);
  }
  return true;
}

}  // namespace pneuma::rig
