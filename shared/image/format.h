// The compact model image: one group's workspace, NBA and product (Algorithm 1) in a versioned,
// little-endian binary layout that the host writes and the firmware reads in place at boot.
//
// Layout, version 1 (all integers little-endian, offsets in bytes from the start of the image):
//
//   header (104 bytes)
//     0  u8[8]  magic "CPLTIMG\0"
//     8  u16    format version (kFormatVersion)
//    10  u16    flags: none are defined, must be 0
//    12  u32    total size of the image in bytes (the buffer must be exactly this)
//    16  u32    CRC-32 (shared/core/crc32.h) over all `total size` bytes, this field as zero
//    20  u16    section count (kSectionCount)
//    22  u16    reserved, 0
//    24  u32    group index (< kMaxScenarioGroups)
//    28  f32    speed (m/s, finite, > 0)
//    32  i32    importance
//    36  u32    initial NBA state
//    40  u64    remote: local proposition bits that are remote propositions
//    48  u32    workspace regions: regions of the whole workspace, the bound of every global
//               region id (at most kMaxWorkspaceRegions, shared/core/region_id.h)
//    52  u32[13] table counts, indexed by Count
//   section table (kSectionCount entries of 12 bytes), at 104
//     u32 offset, u32 length in bytes, u8 element width, u8 section id (= its index),
//     u16 reserved 0
//   sections, in Section order, each at an offset that is a multiple of 8, zero padding between
//   them and after the last one up to the total size (which is therefore a multiple of 8).
//
// Every section is one array of one element type (Kind): kUnsigned arrays use the narrowest of
// u8/u16/u32 that holds their largest value (the writer's choice, recorded as the width; the
// reader accepts any of the three); kFloat32 are IEEE-754 binary32; kU64 are u64; kBytes and
// kBits are u8 (kBits: bit i of the table is bit i%8 of byte i/8, unused high bits zero).
// A section's element count is fixed by the header counts (see expected_count()).
//
// Strings live in one blob: string k is blob[off[k], off[k+1] - 1), followed by one NUL, with no
// NUL inside it. String 0 is the group name, 1 the task text, then one per proposition, one per
// region, one per start (the agent name).
//
// Edges are stored in CSR form: the out-edges of v are [offsets[v], offsets[v+1]), offsets
// non-decreasing from 0 to the edge count. Büchi edges additionally own the cube range
// [cube_offsets[e], cube_offsets[e+1]) of the Cubes table (pos, neg pairs): their guard is the
// disjunction of those cubes.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace couplet::image {

inline constexpr std::array<std::uint8_t, 8> kMagic = {'C', 'P', 'L', 'T', 'I', 'M', 'G', 0};
inline constexpr std::uint16_t kFormatVersion = 1;
inline constexpr std::size_t kAlignment = 8;

// Header field offsets.
inline constexpr std::size_t kMagicOffset = 0;
inline constexpr std::size_t kVersionOffset = 8;
inline constexpr std::size_t kFlagsOffset = 10;
inline constexpr std::size_t kTotalSizeOffset = 12;
inline constexpr std::size_t kCrcOffset = 16;
inline constexpr std::size_t kSectionCountOffset = 20;
inline constexpr std::size_t kReservedOffset = 22;
inline constexpr std::size_t kGroupIndexOffset = 24;
inline constexpr std::size_t kSpeedOffset = 28;
inline constexpr std::size_t kImportanceOffset = 32;
inline constexpr std::size_t kBuchiInitialOffset = 36;
inline constexpr std::size_t kRemoteOffset = 40;
inline constexpr std::size_t kWorkspaceRegionsOffset = 48;
inline constexpr std::size_t kCountsOffset = 52;

// The table sizes the header announces (each a u32 at kCountsOffset + 4 * index).
enum class Count : std::uint8_t {
  kProps,
  kRegions,
  kFtsEdges,
  kBorderEdges,
  kBuchiStates,
  kBuchiEdges,
  kCubes,
  kProductStates,
  kProductEdges,
  kRequirements,
  kStarts,
  kStrings,      // always 2 + props + regions + starts
  kStringBytes,  // blob size, terminators included
};
inline constexpr std::size_t kCountCount = 13;

inline constexpr std::size_t kHeaderSize = kCountsOffset + 4 * kCountCount;  // 104
inline constexpr std::size_t kSectionTableOffset = kHeaderSize;
inline constexpr std::size_t kSectionEntrySize = 12;

enum class Section : std::uint8_t {
  kStringOffsets,        // kUnsigned, strings + 1
  kStringBytes,          // kBytes, string bytes
  kPropGlobal,           // kUnsigned, props: global proposition id (< 64, distinct)
  kRegionGlobal,         // kUnsigned, regions: global region id (< workspace regions)
  kRegionXy,             // kFloat32, 2 * regions: x0, y0, x1, y1, ... (metres)
  kRegionLabels,         // kU64, regions: local proposition bits
  kFtsOffsets,           // kUnsigned, regions + 1
  kFtsTargets,           // kUnsigned, FTS edges: local region
  kFtsWeights,           // kFloat32, FTS edges
  kBorderFrom,           // kUnsigned, border edges: local region
  kBorderTo,             // kUnsigned, border edges: global region id
  kBorderWeights,        // kFloat32, border edges
  kBuchiAccepting,       // kBits, NBA states
  kBuchiOffsets,         // kUnsigned, NBA states + 1
  kBuchiTargets,         // kUnsigned, NBA edges
  kBuchiCubeOffsets,     // kUnsigned, NBA edges + 1
  kCubes,                // kU64, 2 * cubes: pos0, neg0, pos1, neg1, ...
  kStateRegion,          // kUnsigned, product states: local region
  kStateBuchi,           // kUnsigned, product states: NBA state
  kAccepting,            // kBits, product states
  kProductOffsets,       // kUnsigned, product states + 1
  kProductTargets,       // kUnsigned, product edges
  kProductWeights,       // kFloat32, product edges
  kProductRequirements,  // kBytes, product edges: requirement index or 0xFF (ordinary edge)
  kRequirements,         // kU64, requirements: τ of couple-edges, non-empty subsets of remote
  kStartAgent,           // kUnsigned, starts: agent index in the deployment (< kMaxAgents)
  kStartState,           // kUnsigned, starts: product state
};
inline constexpr std::size_t kSectionCount = 27;

// First byte after the section table, rounded up: where the first section may start.
inline constexpr std::size_t kDataOffset =
    (kSectionTableOffset + kSectionCount * kSectionEntrySize + kAlignment - 1) / kAlignment *
    kAlignment;  // 432

enum class Kind : std::uint8_t { kUnsigned, kFloat32, kU64, kBytes, kBits };

struct SectionSpec {
  std::string_view name;
  Kind kind;
};

inline constexpr std::array<SectionSpec, kSectionCount> kSectionSpecs = {{
    {"string offsets", Kind::kUnsigned},
    {"string bytes", Kind::kBytes},
    {"proposition global ids", Kind::kUnsigned},
    {"region global ids", Kind::kUnsigned},
    {"region positions", Kind::kFloat32},
    {"region labels", Kind::kU64},
    {"fts offsets", Kind::kUnsigned},
    {"fts targets", Kind::kUnsigned},
    {"fts weights", Kind::kFloat32},
    {"border sources", Kind::kUnsigned},
    {"border targets", Kind::kUnsigned},
    {"border weights", Kind::kFloat32},
    {"buchi accepting", Kind::kBits},
    {"buchi offsets", Kind::kUnsigned},
    {"buchi targets", Kind::kUnsigned},
    {"buchi cube offsets", Kind::kUnsigned},
    {"cubes", Kind::kU64},
    {"state regions", Kind::kUnsigned},
    {"state buchi states", Kind::kUnsigned},
    {"accepting", Kind::kBits},
    {"product offsets", Kind::kUnsigned},
    {"product targets", Kind::kUnsigned},
    {"product weights", Kind::kFloat32},
    {"product requirements", Kind::kBytes},
    {"requirements", Kind::kU64},
    {"start agents", Kind::kUnsigned},
    {"start states", Kind::kUnsigned},
}};

[[nodiscard]] constexpr std::size_t index(Section s) {
  return static_cast<std::size_t>(s);
}
[[nodiscard]] constexpr std::size_t index(Count c) {
  return static_cast<std::size_t>(c);
}

[[nodiscard]] constexpr bool width_allowed(Kind kind, std::uint8_t width) {
  switch (kind) {
    case Kind::kUnsigned:
      return width == 1 || width == 2 || width == 4;
    case Kind::kFloat32:
      return width == 4;
    case Kind::kU64:
      return width == 8;
    case Kind::kBytes:
    case Kind::kBits:
      return width == 1;
  }
  return false;
}

// The narrowest kUnsigned width that holds `max_value`.
[[nodiscard]] constexpr std::uint8_t narrowest_width(std::uint64_t max_value) {
  if (max_value <= 0xFFu) return 1;
  if (max_value <= 0xFFFFu) return 2;
  return 4;
}

// Elements section `s` must hold, given the header counts (u64: no overflow for any u32 counts).
[[nodiscard]] constexpr std::uint64_t expected_count(
    Section s, const std::array<std::uint32_t, kCountCount>& counts) {
  auto n = [&](Count c) { return static_cast<std::uint64_t>(counts[index(c)]); };
  switch (s) {
    case Section::kStringOffsets:
      return n(Count::kStrings) + 1;
    case Section::kStringBytes:
      return n(Count::kStringBytes);
    case Section::kPropGlobal:
      return n(Count::kProps);
    case Section::kRegionGlobal:
    case Section::kRegionLabels:
      return n(Count::kRegions);
    case Section::kRegionXy:
      return 2 * n(Count::kRegions);
    case Section::kFtsOffsets:
      return n(Count::kRegions) + 1;
    case Section::kFtsTargets:
    case Section::kFtsWeights:
      return n(Count::kFtsEdges);
    case Section::kBorderFrom:
    case Section::kBorderTo:
    case Section::kBorderWeights:
      return n(Count::kBorderEdges);
    case Section::kBuchiAccepting:
      return (n(Count::kBuchiStates) + 7) / 8;
    case Section::kBuchiOffsets:
      return n(Count::kBuchiStates) + 1;
    case Section::kBuchiTargets:
      return n(Count::kBuchiEdges);
    case Section::kBuchiCubeOffsets:
      return n(Count::kBuchiEdges) + 1;
    case Section::kCubes:
      return 2 * n(Count::kCubes);
    case Section::kStateRegion:
    case Section::kStateBuchi:
      return n(Count::kProductStates);
    case Section::kAccepting:
      return (n(Count::kProductStates) + 7) / 8;
    case Section::kProductOffsets:
      return n(Count::kProductStates) + 1;
    case Section::kProductTargets:
    case Section::kProductWeights:
    case Section::kProductRequirements:
      return n(Count::kProductEdges);
    case Section::kRequirements:
      return n(Count::kRequirements);
    case Section::kStartAgent:
    case Section::kStartState:
      return n(Count::kStarts);
  }
  return 0;
}

}  // namespace couplet::image
