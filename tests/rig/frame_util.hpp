// Frames built byte by byte with any version nibble, for the tests of what a receiver
// takes and refuses (rig_encode() always writes the oldest version of a layout).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "rig_protocol.h"

namespace pneuma::rig::testing {

inline std::vector<std::uint8_t> frame_as(std::uint8_t version, std::uint8_t type, std::uint8_t seq,
                                          std::span<const std::uint8_t> payload) {
  std::vector<std::uint8_t> f(payload.size() + RIG_OVERHEAD);
  f[0] = RIG_SOF;
  f[1] = static_cast<std::uint8_t>(version << 4 | type);
  f[2] = static_cast<std::uint8_t>(payload.size());
  f[3] = seq;
  for (std::size_t i = 0; i < payload.size(); ++i) f[RIG_HEADER + i] = payload[i];
  const std::uint16_t crc = rig_crc16(f.data() + 1, payload.size() + 3);
  f[RIG_HEADER + payload.size()] = static_cast<std::uint8_t>(crc >> 8);
  f[RIG_HEADER + payload.size() + 1] = static_cast<std::uint8_t>(crc & 0xFF);
  return f;
}

}  // namespace pneuma::rig::testing
