// Writes the fuzz harness's seed corpus: for every sample message its type byte plus payload
// (the payload decoder's input) and its whole frame under the fuzz key (the stream's input).
#include <cstdio>
#include <string>
#include <vector>

#include "shared/wire/codec.h"
#include "tests/fuzz/fuzz_key.h"
#include "tests/shared/wire/samples.h"

using namespace couplet;
using namespace couplet::wire;

namespace {

bool write(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return false;
  const bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  return std::fclose(f) == 0 && ok;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 || !testing::kWireReady) {
    std::fprintf(stderr, "usage: wire_seeds DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  int i = 0;
  for (const Message& m : testing::sample_messages()) {
    std::vector<std::uint8_t> payload(1 + kMaxPayload);
    const Result<std::size_t> p = encode(m, std::span(payload).subspan(1));
    std::vector<std::uint8_t> frame(kMaxFrameSize);
    const Result<std::size_t> f = encode_frame(fuzz_key(), 3, 1, 0, m, frame);
    if (!p.ok() || !f.ok()) return 1;
    payload[0] = static_cast<std::uint8_t>(type_of(m));
    payload.resize(1 + *p);
    frame.resize(*f);
    if (!write(dir + "/payload_" + std::to_string(i), payload)) return 1;
    if (!write(dir + "/frame_" + std::to_string(i), frame)) return 1;
    ++i;
  }
  std::printf("wrote %d seeds to %s\n", 2 * i, dir.c_str());
  return 0;
}
