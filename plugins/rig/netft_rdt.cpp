// RDT request/record codec (netft_link.hpp); no Asio here, so the fuzzer builds it alone.
#include "rig/netft_link.hpp"

namespace pneuma::rig {

namespace {
std::uint32_t be32(const std::uint8_t* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | p[3];
}
}  // namespace

void rdt_request(std::uint8_t (&out)[8], std::uint16_t command, std::uint32_t count) {
  out[0] = 0x12;
  out[1] = 0x34;
  out[2] = static_cast<std::uint8_t>(command >> 8);
  out[3] = static_cast<std::uint8_t>(command);
  for (int i = 0; i < 4; ++i) out[4 + i] = static_cast<std::uint8_t>(count >> (24 - 8 * i));
}

bool rdt_record(const std::uint8_t* d, std::size_t n, const NetFtOptions& o, FtSample& s) {
  if (n != 36) return false;
  s.rdt_sequence = be32(d);
  s.status = be32(d + 8);
  for (int i = 0; i < 6; ++i) {
    const auto counts = static_cast<std::int32_t>(be32(d + 12 + 4 * i));
    s.wrench[i] = counts / (i < 3 ? o.counts_per_force : o.counts_per_torque);
  }
  return true;
}

}  // namespace pneuma::rig
