// libFuzzer target: the rig frame parser (firmware/protocol, protocol versions 1 and 2)
// and the Net F/T record decoder on arbitrary bytes. Checks, besides no crash/hang/UB:
// every frame the parser accepts has a known version and that version's length for its
// type, re-encodes to bytes the parser accepts again (the same payload; the version
// nibble the oldest with that layout), and a status decodes and re-encodes to the same
// bytes in the same version.
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "rig/netft_link.hpp"
#include "rig_protocol.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  rig_parser p;
  rig_parser_init(&p);
  for (std::size_t i = 0; i < size; ++i)
    for (rig_event e = rig_parser_feed(&p, data[i]); e != RIG_EV_NONE; e = rig_parser_next(&p)) {
      if (e != RIG_EV_FRAME) continue;
      const rig_frame f = p.frame;
      if (f.version < RIG_VERSION_MIN || f.version > RIG_VERSION) std::abort();
      if (rig_payload_len(f.version, f.type) != f.len) std::abort();
      std::uint8_t out[RIG_MAX_FRAME];
      const std::size_t n = rig_encode(out, sizeof out, f.type, f.seq, f.payload, f.len);
      if (n != f.len + RIG_OVERHEAD) std::abort();
      rig_parser q;
      rig_parser_init(&q);
      int frames = 0;
      for (std::size_t k = 0; k < n; ++k)
        for (rig_event g = rig_parser_feed(&q, out[k]); g != RIG_EV_NONE; g = rig_parser_next(&q)) frames += g == RIG_EV_FRAME;
      if (frames != 1 || std::memcmp(q.frame.payload, f.payload, f.len) != 0) std::abort();
      if (q.frame.version != rig_layout_version(f.type, f.len) || q.frame.version > f.version) std::abort();
      rig_status st;
      rig_config cfg;
      if ((rig_decode_status(&f, &st) == 0) != (f.type == RIG_T_STATUS)) std::abort();
      if (f.type == RIG_T_STATUS) {
        std::uint8_t packed[RIG_LEN_STATUS];
        if (st.version != f.version || rig_pack_status(packed, &st) != f.len) std::abort();
        if (std::memcmp(packed, f.payload, f.len) != 0) std::abort();
      }
      if ((rig_decode_config(&f, &cfg) == 0) != (f.type == RIG_T_CONFIG)) std::abort();
    }
  if (p.pos > RIG_MAX_FRAME) std::abort();
  pneuma::rig::FtSample s;
  pneuma::rig::NetFtOptions o;
  if (pneuma::rig::rdt_record(data, size, o, s) != (size == 36)) std::abort();
  return 0;
}
