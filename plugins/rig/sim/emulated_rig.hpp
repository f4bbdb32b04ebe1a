// The emulated rig: the firmware ELF in simavr on its own thread, paced to the wall
// clock, behind a pseudo-terminal. The host opens port() like the Mega2560's /dev/ttyACM0
// (rig.serial with `port: simavr` does this in-process; the pty test does it by hand).
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <string>
#include <thread>

namespace pneuma::rig {

class EmulatedRig {
 public:
  /// Loads the ELF, opens the pty and starts the emulator; throws std::runtime_error.
  explicit EmulatedRig(const std::string& elf_path, std::uint32_t adc_mv = 2500);
  ~EmulatedRig();
  EmulatedRig(const EmulatedRig&) = delete;
  EmulatedRig& operator=(const EmulatedRig&) = delete;

  /// The slave side of the pty, e.g. /dev/pts/3.
  const std::string& port() const { return slave_path_; }
  /// Analog input ch (0..7) in millivolts, applied within one slice (200 us).
  void set_adc_mv(int ch, std::uint32_t mv) { adc_mv_[ch & 7].store(mv, std::memory_order_relaxed); }
  /// The PORTA (valve) state, bit k = valve k.
  std::uint8_t valves() const { return valves_.load(std::memory_order_relaxed); }
  /// How far the emulator is behind the wall clock at worst, s.
  double worst_lag_s() const { return worst_lag_s_.load(std::memory_order_relaxed); }
  double simulated_s() const { return sim_s_.load(std::memory_order_relaxed); }

 private:
  void run(const std::string& elf);

  int master_ = -1, slave_keep_ = -1;
  std::string slave_path_;
  std::array<std::atomic<std::uint32_t>, 8> adc_mv_{};
  std::atomic<std::uint8_t> valves_{0};
  std::atomic<double> worst_lag_s_{0.0}, sim_s_{0.0};
  std::atomic<bool> stop_{false}, ready_{false};
  std::string error_;
  std::thread thread_;
};

}  // namespace pneuma::rig
