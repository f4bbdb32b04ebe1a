// Writes the rig fuzzer's seed corpus into the directory argv[1]: one valid frame of each
// type and version, and a stream of several. Random bytes almost never carry a matching
// CRC-16, so without seeds the fuzzer would not reach the payload decoders.
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "rig_protocol.h"

namespace {

using Bytes = std::vector<std::uint8_t>;

bool write(const std::string& path, const Bytes& b) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return false;
  const bool ok = std::fwrite(b.data(), 1, b.size(), f) == b.size();
  return std::fclose(f) == 0 && ok;
}

Bytes status(std::uint8_t version, std::uint8_t seq) {
  rig_status s{};
  s.version = version;
  s.flags = RIG_F_RESET | RIG_F_DUTY;
  s.valves = 0x96;
  s.commands_ok = 300;
  for (unsigned k = 0; k < RIG_ADC_CHANNELS; ++k) s.adc[k] = static_cast<std::uint16_t>(100 + 70 * k);
  Bytes f(RIG_MAX_FRAME);
  f.resize(rig_encode_status(f.data(), f.size(), seq, &s));
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s DIR\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  Bytes states(RIG_MAX_FRAME), duty(RIG_MAX_FRAME), config(RIG_MAX_FRAME);
  const std::uint8_t d[RIG_VALVES] = {0, 32, 64, 96, 128, 160, 192, 255};
  const rig_config c{400, 50};
  states.resize(rig_encode_states(states.data(), states.size(), 1, 0x55));
  duty.resize(rig_encode_duty(duty.data(), duty.size(), 2, d));
  config.resize(rig_encode_config(config.data(), config.size(), 3, &c));
  Bytes stream = status(1, 4);
  for (const Bytes& b : {status(2, 5), duty, status(2, 6)}) stream.insert(stream.end(), b.begin(), b.end());
  const bool ok = write(dir + "/status_v1", status(1, 7)) && write(dir + "/status_v2", status(2, 8)) &&
                  write(dir + "/states", states) && write(dir + "/duty", duty) && write(dir + "/config", config) &&
                  write(dir + "/stream", stream);
  if (!ok) std::fprintf(stderr, "%s: cannot write the seeds into %s\n", argv[0], dir.c_str());
  return ok ? 0 : 1;
}
