// libFuzzer harness for the deployment record (DeploymentView::from_bytes). The input is the
// record; a declared total size outside the input is set to the input's size and the CRC is
// recomputed over the record with the record's own CRC-32, so that mutations reach the
// validator instead of stopping at the checksum. Besides crashes and sanitizer reports it traps
// when an accepted record breaks what the view promises: counts within capacity, every index in
// range, every table and image inside the record.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

#include "shared/core/capacity.h"
#include "shared/core/crc32.h"
#include "shared/deploy/deployment.h"
#include "tests/fuzz/require.h"

using namespace couplet;
using namespace couplet::deploy;
using couplet::fuzz::require;

namespace {

std::uint32_t load32(const std::vector<std::uint8_t>& b, std::size_t at) {
  std::uint32_t v;
  std::memcpy(&v, b.data() + at, sizeof v);
  return v;
}

void store32(std::vector<std::uint8_t>& b, std::size_t at, std::uint32_t v) {
  std::memcpy(b.data() + at, &v, sizeof v);
}

// Makes the declared size fit the input and the CRC match, as an attacker who can write the
// record would.
void fix_up(std::vector<std::uint8_t>& b) {
  constexpr std::size_t size_at = offsetof(Header, total_size);
  constexpr std::size_t crc_at = offsetof(Header, crc);
  if (b.size() < sizeof(Header)) return;
  std::uint32_t total = load32(b, size_at);
  if (total < sizeof(Header) || total > b.size()) {
    total = static_cast<std::uint32_t>(b.size());
    store32(b, size_at, total);
  }
  store32(b, crc_at, 0);
  store32(b, crc_at, crc32(std::span<const std::uint8_t>(b.data(), total)));
}

bool inside(std::span<const std::uint8_t> part, const std::vector<std::uint8_t>& whole,
            std::size_t total) {
  return part.data() >= whole.data() && part.data() + part.size() <= whole.data() + total;
}

bool bytes_inside(const void* p, std::size_t n, const std::vector<std::uint8_t>& whole,
                  std::size_t total) {
  const auto* c = static_cast<const std::uint8_t*>(p);
  return c >= whole.data() && c + n <= whole.data() + total;
}

void walk(const DeploymentView& v, const std::vector<std::uint8_t>& b) {
  const std::size_t total = v.header().total_size;
  require(total <= b.size());
  require(v.agent_count() >= 1 && v.agent_count() <= kMaxAgents);
  require(v.self() < v.agent_count());
  require(v.group_count() >= 1 && v.group_count() <= kMaxGroups);
  require(v.image_count() <= kMaxImages);
  for (std::size_t i = 0; i < v.agent_count(); ++i) {
    const PeerEntry& p = v.peer(i);
    require(bytes_inside(&p, sizeof p, b, total));
    require(p.group < v.group_count());
    require(!name_view(p.id, kNameBytes).empty());
  }
  for (std::size_t i = 0; i < v.prop_count(); ++i) {
    require(bytes_inside(&v.prop(i), sizeof(PropEntry), b, total));
    require(!name_view(v.prop(i).name, kNameBytes).empty());
  }
  for (std::size_t i = 0; i < v.group_count(); ++i) {
    const GroupEntry& g = v.group(i);
    require(bytes_inside(&g, sizeof g, b, total));
    require(g.image_index == kNoImage || g.image_index < v.image_count());
  }
  std::uint32_t sum = 0;
  for (std::size_t i = 0; i < v.image_count(); ++i) {
    const std::span<const std::uint8_t> image = v.image(i);
    require(!image.empty() && inside(image, b, total));
    for (std::uint8_t byte : image) sum += byte;  // every byte readable (ASan checks)
  }
  require(v.group(v.peer(v.self()).group).image_index != kNoImage);
  (void)sum;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // A heap copy: aligned for the header, and ASan sees a read past the input's end.
  std::vector<std::uint8_t> b(data, data + size);
  fix_up(b);
  const Result<DeploymentView> v = DeploymentView::from_bytes(b);
  if (!v.ok()) {
    require(v.status() != Status::kOk);
    return 0;
  }
  walk(*v, b);
  return 0;
}
