// A stand-in for a rig still running the version-1 firmware, behind a pty: like that
// firmware's parser it takes version-1 frames only, and it answers every command with a
// version-1 STATUS (28-byte payload, ADC0..7 as given). For the host's side of "v1 still
// understood"; the real version-2 firmware is tested in simavr.
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <string>
#include <thread>

#include "rig_protocol.h"
#include "rig/sim/pty.hpp"

namespace pneuma::rig::testing {

class Version1Rig {
 public:
  explicit Version1Rig(const std::array<std::uint16_t, RIG_ADC_CHANNELS_V1>& adc) : adc_(adc) {
    thread_ = std::thread([this] { run(); });
  }
  ~Version1Rig() {
    stop_.store(true);
    thread_.join();
  }
  Version1Rig(const Version1Rig&) = delete;
  Version1Rig& operator=(const Version1Rig&) = delete;

  const std::string& port() const { return pty_.slave_path(); }
  int answered() const { return answered_.load(); }
  int refused() const { return refused_.load(); }  ///< frames of another version than 1

 private:
  void run() {
    rig_parser p;
    rig_parser_init(&p);
    rig_status st{};
    st.version = 1;
    st.flags = RIG_F_RESET;
    st.valves = RIG_VENT_MASK;
    for (unsigned k = 0; k < RIG_ADC_CHANNELS_V1; ++k) st.adc[k] = adc_[k];
    std::uint8_t in[256], out[RIG_MAX_FRAME];
    while (!stop_.load()) {
      const std::size_t n = pty_.read(in, sizeof in);
      for (std::size_t i = 0; i < n; ++i)
        for (rig_event e = rig_parser_feed(&p, in[i]); e != RIG_EV_NONE; e = rig_parser_next(&p)) {
          if (e != RIG_EV_FRAME || p.frame.type == RIG_T_STATUS) continue;
          if (p.frame.version != 1) {
            ++refused_;
            continue;
          }
          const std::uint8_t extra = p.frame.type == RIG_T_CONFIG ? RIG_F_CONFIG : 0;
          if (p.frame.type == RIG_T_STATES) st.valves = p.frame.payload[0];
          ++st.commands_ok;
          st.flags = static_cast<std::uint8_t>((st.flags & RIG_F_RESET) | extra);
          pty_.write({out, rig_encode_status(out, sizeof out, p.frame.seq, &st)});
          st.flags &= static_cast<std::uint8_t>(~RIG_F_RESET);
          ++answered_;
        }
      std::this_thread::sleep_for(std::chrono::microseconds(100));
    }
  }

  std::array<std::uint16_t, RIG_ADC_CHANNELS_V1> adc_;
  Pty pty_;
  std::atomic<bool> stop_{false};
  std::atomic<int> answered_{0}, refused_{0};
  std::thread thread_;
};

}  // namespace pneuma::rig::testing
