// Adds to the deployment harness's corpus (DIR, which holds the real records of
// tests/fuzz/seeds/deployment/) one record an attacker would write: a real record whose peer
// table is grown past the agent capacity (kMaxAgents + 44 copies of its first peer), sizes and
// CRC fixed up. The layout comes from deployment.h, so the seed follows format changes.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <span>
#include <string>
#include <vector>

#include "shared/core/capacity.h"
#include "shared/core/crc32.h"
#include "shared/deploy/deployment.h"

using namespace couplet;
using namespace couplet::deploy;

namespace {

std::vector<std::uint8_t> grow_peers(std::vector<std::uint8_t> b, std::size_t peers) {
  Header h;
  std::memcpy(&h, b.data(), sizeof h);
  PeerEntry first;
  std::memcpy(&first, b.data() + h.peers_offset, sizeof first);
  b.resize((b.size() + 7) / 8 * 8, 0);
  h.peers_offset = static_cast<std::uint32_t>(b.size());
  for (std::size_t i = 0; i < peers; ++i) {
    const auto* p = reinterpret_cast<const std::uint8_t*>(&first);
    b.insert(b.end(), p, p + sizeof first);
  }
  h.agent_count = static_cast<std::uint16_t>(peers);
  h.total_size = static_cast<std::uint32_t>(b.size());
  h.crc = 0;
  std::memcpy(b.data(), &h, sizeof h);
  h.crc = crc32(b);
  std::memcpy(b.data(), &h, sizeof h);
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: deployment_seeds DIR\n");
    return 2;
  }
  namespace fs = std::filesystem;
  for (const auto& entry : fs::directory_iterator(argv[1])) {
    if (entry.path().extension() != ".record") continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::vector<std::uint8_t> b((std::istreambuf_iterator<char>(in)), {});
    if (b.size() < sizeof(Header)) continue;
    const std::vector<std::uint8_t> grown = grow_peers(b, kMaxAgents + 44);
    const fs::path out = fs::path(argv[1]) / ("over-capacity-" + entry.path().stem().string());
    std::ofstream(out, std::ios::binary)
        .write(reinterpret_cast<const char*>(grown.data()),
               static_cast<std::streamsize>(grown.size()));
    std::printf("wrote %s\n", out.c_str());
    return 0;
  }
  std::fprintf(stderr, "deployment_seeds: no .record in %s\n", argv[1]);
  return 1;
}
