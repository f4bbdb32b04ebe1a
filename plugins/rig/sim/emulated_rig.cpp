// EmulatedRig: pty plumbing and wall-clock pacing around AvrEmulator.
#include "sim/emulated_rig.hpp"

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#include "sim/avr_emulator.hpp"

namespace pneuma::rig {

namespace {
constexpr std::uint64_t kSliceCycles = AvrEmulator::kFrequencyHz / 5000;  // 200 us
}

EmulatedRig::EmulatedRig(const std::string& elf_path, std::uint32_t adc_mv) {
  for (auto& a : adc_mv_) a.store(adc_mv);
  master_ = posix_openpt(O_RDWR | O_NOCTTY);
  if (master_ < 0 || grantpt(master_) != 0 || unlockpt(master_) != 0)
    throw std::runtime_error("emulated rig: cannot open a pseudo-terminal");
  char name[128];
  if (ptsname_r(master_, name, sizeof name) != 0) throw std::runtime_error("emulated rig: ptsname failed");
  slave_path_ = name;
  // Raw mode on the slave before the host opens it; keeping a descriptor open means the
  // master never reads EIO while the host closes and reopens (reconnect).
  slave_keep_ = ::open(name, O_RDWR | O_NOCTTY);
  termios t{};
  if (slave_keep_ < 0 || tcgetattr(slave_keep_, &t) != 0) throw std::runtime_error("emulated rig: cannot open " + slave_path_);
  cfmakeraw(&t);
  tcsetattr(slave_keep_, TCSANOW, &t);
  fcntl(master_, F_SETFL, fcntl(master_, F_GETFL) | O_NONBLOCK);
  thread_ = std::thread([this, elf_path] { run(elf_path); });
  while (!ready_.load()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  if (!error_.empty()) {
    thread_.join();
    ::close(master_);
    ::close(slave_keep_);
    throw std::runtime_error(error_);
  }
}

EmulatedRig::~EmulatedRig() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
  if (slave_keep_ >= 0) ::close(slave_keep_);
  if (master_ >= 0) ::close(master_);
}

void EmulatedRig::run(const std::string& elf) {
  std::unique_ptr<AvrEmulator> emu;
  try {
    emu = std::make_unique<AvrEmulator>(elf);
  } catch (const std::exception& e) {
    error_ = e.what();
    ready_.store(true);
    return;
  }
  ready_.store(true);
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  std::uint8_t in[256];
  std::vector<std::uint8_t> out;
  std::array<std::uint32_t, 8> applied{};
  applied.fill(~0u);
  while (!stop_.load(std::memory_order_relaxed)) {
    const ssize_t n = ::read(master_, in, sizeof in);
    if (n > 0) emu->send({in, static_cast<std::size_t>(n)});
    for (int ch = 0; ch < 8; ++ch) {
      const std::uint32_t mv = adc_mv_[ch].load(std::memory_order_relaxed);
      if (mv != applied[ch]) emu->set_adc_mv(ch, applied[ch] = mv);
    }
    try {
      emu->run_cycles(kSliceCycles);
    } catch (const std::exception&) {
      break;  // the firmware stopped: the host sees a silent link
    }
    out.clear();
    for (const auto& b : emu->take_output()) out.push_back(b.value);
    emu->take_edges();
    for (std::size_t off = 0; off < out.size();) {  // the pty buffer holds kilobytes: no loss at 1 kHz
      const ssize_t w = ::write(master_, out.data() + off, out.size() - off);
      if (w <= 0) break;
      off += static_cast<std::size_t>(w);
    }
    valves_.store(emu->porta(), std::memory_order_relaxed);
    const double sim = emu->time_s();
    sim_s_.store(sim, std::memory_order_relaxed);
    const auto due = t0 + std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(sim));
    const auto now = clock::now();
    if (due > now) {
      std::this_thread::sleep_until(due);
    } else {
      const double lag = std::chrono::duration<double>(now - due).count();
      if (lag > worst_lag_s_.load(std::memory_order_relaxed)) worst_lag_s_.store(lag, std::memory_order_relaxed);
    }
  }
}

}  // namespace pneuma::rig
