// Test harness around the emulated firmware: send a command, run simulated time until its
// status frame has left the UART, read the valve pins. Skips (GTEST_SKIP in the caller)
// when the firmware or libsimavr were not built.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "rig_protocol.h"
#include "rig/sim/avr_emulator.hpp"

namespace pneuma::rig::testing {

/// Empty when the emulator tests can run, else why they cannot.
inline std::string emulator_missing() {
#if !defined(PNEUMA_RIG_HAVE_SIMAVR)
  return "libsimavr not found at configure time (apt-get install libsimavr-dev)";
#elif !defined(PNEUMA_RIG_FIRMWARE_ELF)
  return "avr-gcc not found at configure time: no firmware ELF (apt-get install gcc-avr avr-libc binutils-avr)";
#else
  return {};
#endif
}

inline std::string firmware_elf() {
#ifdef PNEUMA_RIG_FIRMWARE_ELF
  return PNEUMA_RIG_FIRMWARE_ELF;
#else
  return {};
#endif
}

#define SKIP_WITHOUT_EMULATOR()                                                           \
  do {                                                                                    \
    if (const std::string why = ::pneuma::rig::testing::emulator_missing(); !why.empty()) \
      GTEST_SKIP() << "emulated-firmware test skipped: " << why;                          \
  } while (0)

constexpr double kCyclesPerUs = AvrEmulator::kFrequencyHz / 1e6;

struct Reply {
  rig_status status{};
  std::uint8_t seq = 0;
  std::size_t frame_bytes = 0;        ///< the status frame's length on the wire
  std::uint64_t sent_cycle = 0;       ///< cycle the command's first byte went to the UART
  std::uint64_t last_byte_cycle = 0;  ///< cycle the status's last byte was written to UDR0
};

class Harness {
 public:
  Harness() : emu(firmware_elf()) { rig_parser_init(&parser); }

  /// Sends a frame and runs until the status answering it has been written out, at most
  /// max_us; the statuses seen go to `replies`.
  std::optional<Reply> exchange(const std::vector<std::uint8_t>& frame, double max_us = 2000) {
    const std::uint64_t start = emu.cycle();
    const std::size_t before = replies.size();
    emu.send(frame);
    const auto limit = static_cast<std::uint64_t>(max_us * kCyclesPerUs);
    while (emu.cycle() - start < limit) {
      emu.run_cycles(16);
      pump(start);
      if (replies.size() > before) return replies.back();
    }
    return std::nullopt;
  }

  /// Runs simulated time, reading whatever the firmware sends.
  void run_us(double us) {
    const std::uint64_t start = emu.cycle();
    emu.run_cycles(static_cast<std::uint64_t>(us * kCyclesPerUs));
    pump(start);
  }

  /// The firmware's status as one more STATES command (all vented) reads it; a status
  /// of version 0 when none came.
  rig_status counters(std::uint8_t seq) {
    const auto r = exchange(states(seq, RIG_VENT_MASK));
    return r ? r->status : rig_status{};
  }

  std::vector<std::uint8_t> states(std::uint8_t seq, std::uint8_t bits) {
    std::vector<std::uint8_t> f(RIG_MAX_FRAME);
    f.resize(rig_encode_states(f.data(), f.size(), seq, bits));
    return f;
  }
  std::vector<std::uint8_t> duty(std::uint8_t seq, const std::uint8_t d[8]) {
    std::vector<std::uint8_t> f(RIG_MAX_FRAME);
    f.resize(rig_encode_duty(f.data(), f.size(), seq, d));
    return f;
  }
  std::vector<std::uint8_t> config(std::uint8_t seq, std::uint16_t period_100us, std::uint16_t watchdog_ms) {
    const rig_config c{period_100us, watchdog_ms};
    std::vector<std::uint8_t> f(RIG_MAX_FRAME);
    f.resize(rig_encode_config(f.data(), f.size(), seq, &c));
    return f;
  }

  AvrEmulator emu;
  rig_parser parser;
  std::vector<Reply> replies;
  std::vector<AvrEmulator::Edge> edges;  ///< every PORTA change so far

 private:
  void pump(std::uint64_t sent) {
    for (const auto& e : emu.take_edges()) edges.push_back(e);
    for (const auto& b : emu.take_output())
      for (rig_event e = rig_parser_feed(&parser, b.value); e != RIG_EV_NONE; e = rig_parser_next(&parser)) {
        Reply r;
        if (e != RIG_EV_FRAME || rig_decode_status(&parser.frame, &r.status) != 0) continue;
        r.seq = parser.frame.seq;
        r.frame_bytes = parser.frame.len + RIG_OVERHEAD;
        r.sent_cycle = sent;
        r.last_byte_cycle = b.cycle;
        replies.push_back(r);
      }
  }
};

}  // namespace pneuma::rig::testing
