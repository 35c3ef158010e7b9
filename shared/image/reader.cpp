#include "shared/image/reader.h"

#include <bit>
#include <cmath>

#include "shared/core/capacity.h"
#include "shared/core/crc32.h"

namespace couplet::image {
namespace {

// Byte-wise loads: the buffer may sit at any address and the host may be of any endianness.
std::uint16_t le16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}
std::uint32_t le32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}
std::uint64_t le64(const std::uint8_t* p) {
  return static_cast<std::uint64_t>(le32(p)) | (static_cast<std::uint64_t>(le32(p + 4)) << 32);
}

bool all_zero(const std::uint8_t* p, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i)
    if (p[i] != 0) return false;
  return true;
}

bool valid_weight(float w) {
  return std::isfinite(w) && w >= 0.0f;
}

PropSet prop_mask(std::uint32_t props) {
  return props >= 64 ? ~PropSet{0} : (PropSet{1} << props) - 1;
}

// The leading checks both from_bytes and declared_size make.
Status check_prefix(std::span<const std::uint8_t> bytes) {
  const std::size_t n = bytes.size() < kMagic.size() ? bytes.size() : kMagic.size();
  for (std::size_t i = 0; i < n; ++i)
    if (bytes[i] != kMagic[i]) return Status::kBadMagic;
  if (bytes.size() < kHeaderSize) return Status::kTruncated;
  if (le16(bytes.data() + kVersionOffset) != kFormatVersion) return Status::kBadVersion;
  if (le16(bytes.data() + kFlagsOffset) != 0) return Status::kBadVersion;
  return Status::kOk;
}

}  // namespace

std::uint32_t image_checksum(std::span<const std::uint8_t> image) {
  if (image.size() < kCrcOffset + 4) return crc32(image);
  static constexpr std::uint8_t kZero[4] = {0, 0, 0, 0};
  std::uint32_t crc = crc32(image.first(kCrcOffset));
  crc = crc32(kZero, crc);
  return crc32(image.subspan(kCrcOffset + 4), crc);
}

Result<std::uint32_t> ImageView::declared_size(std::span<const std::uint8_t> bytes) {
  COUPLET_TRY(check_prefix(bytes));
  return le32(bytes.data() + kTotalSizeOffset);
}

Result<ImageView> ImageView::from_bytes(std::span<const std::uint8_t> bytes) {
  COUPLET_TRY(check_prefix(bytes));
  const std::uint32_t total = le32(bytes.data() + kTotalSizeOffset);
  if (total > bytes.size()) return Status::kTruncated;
  if (total < bytes.size()) return Status::kCorrupt;
  if (le32(bytes.data() + kCrcOffset) != image_checksum(bytes)) return Status::kBadChecksum;

  ImageView v;
  v.base_ = bytes.data();
  v.size_ = total;
  COUPLET_TRY(v.read_layout());
  COUPLET_TRY(v.check_strings());
  COUPLET_TRY(v.check_workspace());
  COUPLET_TRY(v.check_buchi());
  COUPLET_TRY(v.check_product());
  return v;
}

Status ImageView::read_layout() {
  const std::uint8_t* b = base_;
  if (le16(b + kSectionCountOffset) != kSectionCount) return Status::kCorrupt;
  if (le16(b + kReservedOffset) != 0) return Status::kCorrupt;
  if (size_ % kAlignment != 0 || size_ < kDataOffset) return Status::kCorrupt;

  group_index_ = le32(b + kGroupIndexOffset);
  speed_ = std::bit_cast<float>(le32(b + kSpeedOffset));
  importance_ = static_cast<std::int32_t>(le32(b + kImportanceOffset));
  buchi_initial_ = le32(b + kBuchiInitialOffset);
  remote_ = le64(b + kRemoteOffset);
  workspace_regions_ = le32(b + kWorkspaceRegionsOffset);
  for (std::size_t i = 0; i < kCountCount; ++i) counts_[i] = le32(b + kCountsOffset + 4 * i);

  auto n = [&](Count c) { return static_cast<std::uint64_t>(counts_[index(c)]); };
  if (n(Count::kStrings) != 2 + n(Count::kProps) + n(Count::kRegions) + n(Count::kStarts))
    return Status::kCorrupt;
  if (n(Count::kBuchiStates) == 0) return Status::kCorrupt;  // an NBA has its initial state
  static_assert(kMaxRequirements < planner::kNoRequirement);
  if (n(Count::kProps) > static_cast<std::uint64_t>(kMaxPropositions) ||
      n(Count::kRegions) > kMaxRegions ||
      n(Count::kFtsEdges) + n(Count::kBorderEdges) > kMaxFtsEdges ||
      n(Count::kBuchiStates) > kMaxBuchiStates || n(Count::kBuchiEdges) > kMaxBuchiEdges ||
      n(Count::kCubes) > kMaxCubes || n(Count::kProductStates) > kMaxProductStates ||
      n(Count::kProductEdges) > kMaxProductEdges || n(Count::kRequirements) > kMaxRequirements ||
      n(Count::kStarts) > kMaxAgents || workspace_regions_ > kMaxWorkspaceRegions)
    return Status::kCapacityExceeded;
  // Group indices are bits of 64-bit masks and u8 fields in the agent (shared/core/capacity.h).
  if (group_index_ >= kMaxScenarioGroups) return Status::kOutOfRange;

  // Sections in order, each 8-aligned, inside the image, after the previous one; every byte no
  // section covers is zero, so a valid image has exactly one byte string per content.
  std::uint64_t cursor = kSectionTableOffset + kSectionCount * kSectionEntrySize;
  for (std::size_t i = 0; i < kSectionCount; ++i) {
    const std::uint8_t* e = b + kSectionTableOffset + i * kSectionEntrySize;
    SectionInfo s;
    s.offset = le32(e);
    s.length = le32(e + 4);
    s.width = e[8];
    if (e[9] != i || le16(e + 10) != 0) return Status::kCorrupt;
    if (!width_allowed(kSectionSpecs[i].kind, s.width)) return Status::kCorrupt;
    if (s.length % s.width != 0 ||
        s.length / s.width != expected_count(static_cast<Section>(i), counts_))
      return Status::kCorrupt;
    const std::uint64_t end = static_cast<std::uint64_t>(s.offset) + s.length;
    if (end > size_) return Status::kOutOfRange;
    if (s.offset % kAlignment != 0 || s.offset < cursor) return Status::kCorrupt;
    if (!all_zero(b + cursor, s.offset - cursor)) return Status::kCorrupt;
    cursor = end;
    sections_[i] = s;
  }
  if (!all_zero(b + cursor, size_ - cursor)) return Status::kCorrupt;
  return Status::kOk;
}

Status ImageView::check_strings() const {
  const std::uint32_t strings = count(Count::kStrings);
  const std::uint32_t blob_size = count(Count::kStringBytes);
  const std::uint8_t* blob = base_ + section(Section::kStringBytes).offset;
  if (uint_at(Section::kStringOffsets, 0) != 0) return Status::kCorrupt;
  for (std::uint32_t k = 0; k < strings; ++k) {
    const std::uint32_t a = uint_at(Section::kStringOffsets, k);
    const std::uint32_t z = uint_at(Section::kStringOffsets, k + 1);
    if (z > blob_size) return Status::kOutOfRange;
    if (z <= a) return Status::kCorrupt;  // each string owns at least its terminator
    if (blob[z - 1] != 0) return Status::kCorrupt;
    for (std::uint32_t j = a; j + 1 < z; ++j)
      if (blob[j] == 0) return Status::kCorrupt;
  }
  if (uint_at(Section::kStringOffsets, strings) != blob_size) return Status::kCorrupt;
  return Status::kOk;
}

Status ImageView::check_csr(Section offsets, std::uint32_t nodes, std::uint32_t edges) const {
  if (uint_at(offsets, 0) != 0) return Status::kCorrupt;
  for (std::uint32_t v = 0; v < nodes; ++v)
    if (uint_at(offsets, v + 1) < uint_at(offsets, v)) return Status::kCorrupt;
  if (uint_at(offsets, nodes) != edges) return Status::kCorrupt;
  return Status::kOk;
}

Status ImageView::check_bit_padding(Section bits, std::uint32_t n) const {
  if (n % 8 == 0) return Status::kOk;
  const std::uint8_t last = base_[section(bits).offset + n / 8];
  return (last >> (n % 8)) == 0 ? Status::kOk : Status::kCorrupt;
}

Status ImageView::check_workspace() const {
  if (!std::isfinite(speed_) || !(speed_ > 0.0f)) return Status::kCorrupt;
  const PropSet mask = prop_mask(prop_count());
  if ((remote_ & ~mask) != 0) return Status::kOutOfRange;
  PropSet seen = 0;
  for (std::uint32_t i = 0; i < prop_count(); ++i) {
    const std::uint32_t g = uint_at(Section::kPropGlobal, i);
    if (g >= static_cast<std::uint32_t>(kMaxPropositions)) return Status::kOutOfRange;
    if ((seen >> g) & 1u) return Status::kCorrupt;
    seen |= PropSet{1} << g;
  }

  const std::uint32_t regions = region_count();
  for (std::uint32_t r = 0; r < regions; ++r) {
    if (region_global(r) >= workspace_regions_) return Status::kOutOfRange;
    const PropSet labels = region_labels(r);
    if ((labels & ~mask) != 0) return Status::kOutOfRange;
    // A remote proposition labels no region of the partial workspace (docs/design.md §3.3).
    if ((labels & remote_) != 0) return Status::kCorrupt;
    if (!std::isfinite(region_x(r)) || !std::isfinite(region_y(r))) return Status::kCorrupt;
  }

  COUPLET_TRY(check_csr(Section::kFtsOffsets, regions, fts_edge_count()));
  for (std::uint32_t e = 0; e < fts_edge_count(); ++e) {
    if (fts_target(e) >= regions) return Status::kOutOfRange;
    if (!valid_weight(fts_weight(e))) return Status::kCorrupt;
  }
  for (std::uint32_t i = 0; i < border_edge_count(); ++i) {
    if (border_from(i) >= regions) return Status::kOutOfRange;
    if (border_to_global(i) >= workspace_regions_) return Status::kOutOfRange;
    if (!valid_weight(border_weight(i))) return Status::kCorrupt;
  }
  return Status::kOk;
}

Status ImageView::check_buchi() const {
  const std::uint32_t states = buchi_state_count();
  if (buchi_initial_ >= states) return Status::kOutOfRange;
  COUPLET_TRY(check_bit_padding(Section::kBuchiAccepting, states));
  COUPLET_TRY(check_csr(Section::kBuchiOffsets, states, buchi_edge_count()));
  for (std::uint32_t e = 0; e < buchi_edge_count(); ++e)
    if (buchi_target(e) >= states) return Status::kOutOfRange;
  COUPLET_TRY(check_csr(Section::kBuchiCubeOffsets, buchi_edge_count(), cube_count()));
  const PropSet mask = prop_mask(prop_count());
  for (std::uint32_t i = 0; i < cube_count(); ++i) {
    const Cube c = cube(i);
    if (((c.pos | c.neg) & ~mask) != 0) return Status::kOutOfRange;
  }
  return Status::kOk;
}

Status ImageView::check_product() const {
  const std::uint32_t states = product_state_count();
  for (std::uint32_t s = 0; s < states; ++s) {
    if (state_region(s) >= region_count()) return Status::kOutOfRange;
    if (state_buchi(s) >= buchi_state_count()) return Status::kOutOfRange;
    // State-based acceptance carries over from the NBA (docs/design.md §3.6).
    if (accepting(s) != buchi_accepting(state_buchi(s))) return Status::kCorrupt;
  }
  COUPLET_TRY(check_bit_padding(Section::kAccepting, states));
  COUPLET_TRY(check_csr(Section::kProductOffsets, states, product_edge_count()));
  for (std::uint32_t e = 0; e < product_edge_count(); ++e) {
    if (product_target(e) >= states) return Status::kOutOfRange;
    if (!valid_weight(product_weight(e))) return Status::kCorrupt;
    const std::uint8_t req = product_requirement(e);
    if (req != planner::kNoRequirement && req >= requirement_count()) return Status::kOutOfRange;
  }
  for (std::uint32_t i = 0; i < requirement_count(); ++i) {
    const PropSet tau = requirement(i);
    if (tau == 0 || (tau & ~remote_) != 0) return Status::kCorrupt;
  }
  for (std::uint32_t i = 0; i < start_count(); ++i) {
    if (start_agent_index(i) >= kMaxAgents) return Status::kOutOfRange;
    if (start_state(i) >= states) return Status::kOutOfRange;
  }
  return Status::kOk;
}

std::uint32_t ImageView::uint_at(Section s, std::uint32_t i) const {
  const SectionInfo& info = sections_[index(s)];
  const std::uint8_t* p = base_ + info.offset + static_cast<std::size_t>(i) * info.width;
  switch (info.width) {
    case 1:
      return *p;
    case 2:
      return le16(p);
    default:
      return le32(p);
  }
}

std::uint64_t ImageView::u64_at(Section s, std::uint32_t i) const {
  return le64(base_ + sections_[index(s)].offset + static_cast<std::size_t>(i) * 8);
}

float ImageView::float_at(Section s, std::uint32_t i) const {
  return std::bit_cast<float>(le32(base_ + sections_[index(s)].offset + std::size_t{4} * i));
}

bool ImageView::bit_at(Section s, std::uint32_t i) const {
  return ((base_[sections_[index(s)].offset + i / 8] >> (i % 8)) & 1u) != 0;
}

std::string_view ImageView::string_at(std::uint32_t k) const {
  const std::uint32_t a = uint_at(Section::kStringOffsets, k);
  const std::uint32_t z = uint_at(Section::kStringOffsets, k + 1);
  const char* blob = reinterpret_cast<const char*>(base_ + section(Section::kStringBytes).offset);
  return {blob + a, static_cast<std::size_t>(z - a - 1)};
}

std::uint8_t ImageView::prop_global(std::uint32_t i) const {
  return static_cast<std::uint8_t>(uint_at(Section::kPropGlobal, i));
}
std::string_view ImageView::region_name(std::uint32_t r) const {
  return string_at(2 + prop_count() + r);
}
RegionId ImageView::region_global(std::uint32_t r) const {
  return uint_at(Section::kRegionGlobal, r);
}
float ImageView::region_x(std::uint32_t r) const {
  return float_at(Section::kRegionXy, 2 * r);
}
float ImageView::region_y(std::uint32_t r) const {
  return float_at(Section::kRegionXy, 2 * r + 1);
}
PropSet ImageView::region_labels(std::uint32_t r) const {
  return u64_at(Section::kRegionLabels, r);
}

std::uint32_t ImageView::fts_begin(std::uint32_t r) const {
  return uint_at(Section::kFtsOffsets, r);
}
std::uint32_t ImageView::fts_target(std::uint32_t e) const {
  return uint_at(Section::kFtsTargets, e);
}
float ImageView::fts_weight(std::uint32_t e) const {
  return float_at(Section::kFtsWeights, e);
}
std::uint32_t ImageView::border_from(std::uint32_t i) const {
  return uint_at(Section::kBorderFrom, i);
}
RegionId ImageView::border_to_global(std::uint32_t i) const {
  return uint_at(Section::kBorderTo, i);
}
float ImageView::border_weight(std::uint32_t i) const {
  return float_at(Section::kBorderWeights, i);
}

bool ImageView::buchi_accepting(std::uint32_t q) const {
  return bit_at(Section::kBuchiAccepting, q);
}
std::uint32_t ImageView::buchi_begin(std::uint32_t q) const {
  return uint_at(Section::kBuchiOffsets, q);
}
std::uint32_t ImageView::buchi_target(std::uint32_t e) const {
  return uint_at(Section::kBuchiTargets, e);
}
std::uint32_t ImageView::guard_begin(std::uint32_t e) const {
  return uint_at(Section::kBuchiCubeOffsets, e);
}
Cube ImageView::cube(std::uint32_t i) const {
  return {u64_at(Section::kCubes, 2 * i), u64_at(Section::kCubes, 2 * i + 1)};
}

std::uint32_t ImageView::state_region(std::uint32_t s) const {
  return uint_at(Section::kStateRegion, s);
}
std::uint32_t ImageView::state_buchi(std::uint32_t s) const {
  return uint_at(Section::kStateBuchi, s);
}
bool ImageView::accepting(std::uint32_t s) const {
  return bit_at(Section::kAccepting, s);
}
std::uint32_t ImageView::product_begin(std::uint32_t s) const {
  return uint_at(Section::kProductOffsets, s);
}
std::uint32_t ImageView::product_target(std::uint32_t e) const {
  return uint_at(Section::kProductTargets, e);
}
float ImageView::product_weight(std::uint32_t e) const {
  return float_at(Section::kProductWeights, e);
}
std::uint8_t ImageView::product_requirement(std::uint32_t e) const {
  return base_[section(Section::kProductRequirements).offset + e];
}
PropSet ImageView::requirement(std::uint32_t i) const {
  return u64_at(Section::kRequirements, i);
}

std::uint32_t ImageView::start_agent_index(std::uint32_t i) const {
  return uint_at(Section::kStartAgent, i);
}
std::string_view ImageView::start_agent_name(std::uint32_t i) const {
  return string_at(2 + prop_count() + region_count() + i);
}
std::uint32_t ImageView::start_state(std::uint32_t i) const {
  return uint_at(Section::kStartState, i);
}

Status product_edges(const ImageView& image, std::span<planner::EdgeInput> out) {
  if (out.size() < image.product_edge_count()) return Status::kCapacityExceeded;
  const std::uint32_t n = image.product_state_count();
  for (std::uint32_t s = 0; s < n; ++s)
    for (std::uint32_t e = image.product_begin(s); e < image.product_end(s); ++e)
      out[e] = {s, image.product_target(e), image.product_weight(e), image.product_requirement(e)};
  return Status::kOk;
}

}  // namespace couplet::image
