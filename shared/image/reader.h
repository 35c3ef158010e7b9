// Reads a model image (shared/image/format.h) in place: a strict validator that checks every
// offset and index once, then accessors that decode the narrow fields without allocating.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "shared/core/region_id.h"
#include "shared/core/status.h"
#include "shared/image/format.h"
#include "shared/logic/guard.h"
#include "shared/planner/graph.h"

namespace couplet::image {

struct SectionInfo {
  std::uint32_t offset = 0;
  std::uint32_t length = 0;  // bytes
  std::uint8_t width = 0;    // bytes per element

  [[nodiscard]] std::uint32_t count() const { return width == 0 ? 0 : length / width; }
};

// A validated image. It borrows the bytes: they must outlive the view and stay unchanged.
// Accessor indices must be below the matching count (unchecked: the validator already proved
// that every index stored in the image is in range).
class ImageView {
 public:
  // Validates `bytes`, which must be exactly one image. Returns, in the order checked:
  //   kTruncated          shorter than the header, or than the total size it announces
  //   kBadMagic           not a model image
  //   kBadVersion         another format version, or flags this version does not define
  //   kCorrupt            longer than the total size it announces
  //   kBadChecksum        CRC mismatch
  //   kCorrupt            section table or counts inconsistent (wrong section count, id, width,
  //                       length, alignment, overlap, non-zero padding or reserved bytes),
  //                       unsorted CSR offsets, bad strings, non-finite or negative numbers
  //   kCapacityExceeded   a table larger than the firmware capacities (shared/core/capacity.h),
  //                       or a workspace above kMaxWorkspaceRegions (shared/core/region_id.h)
  //   kOutOfRange         a group index >= kMaxScenarioGroups, a section past the end, or an
  //                       index past the end of its table
  [[nodiscard]] static Result<ImageView> from_bytes(std::span<const std::uint8_t> bytes);

  // The total size a buffer that starts with an image header announces (magic and version
  // checked, nothing else): lets a reader holding a larger buffer (a flash partition) slice it.
  [[nodiscard]] static Result<std::uint32_t> declared_size(std::span<const std::uint8_t> bytes);

  [[nodiscard]] std::span<const std::uint8_t> bytes() const { return {base_, size_}; }
  [[nodiscard]] std::uint32_t size_bytes() const { return size_; }
  [[nodiscard]] SectionInfo section(Section s) const { return sections_[index(s)]; }
  [[nodiscard]] std::uint32_t count(Count c) const { return counts_[index(c)]; }

  // Group.
  [[nodiscard]] std::string_view group_name() const { return string_at(0); }
  [[nodiscard]] std::string_view task() const { return string_at(1); }
  [[nodiscard]] std::uint32_t group_index() const { return group_index_; }
  [[nodiscard]] float speed() const { return speed_; }
  [[nodiscard]] std::int32_t importance() const { return importance_; }
  [[nodiscard]] std::uint32_t workspace_regions() const { return workspace_regions_; }

  // Propositions: bit i of every PropSet in the image is local proposition i.
  [[nodiscard]] std::uint32_t prop_count() const { return count(Count::kProps); }
  [[nodiscard]] std::string_view prop_name(std::uint32_t i) const { return string_at(2 + i); }
  [[nodiscard]] std::uint8_t prop_global(std::uint32_t i) const;
  [[nodiscard]] PropSet remote() const { return remote_; }

  // Regions of the partial workspace.
  [[nodiscard]] std::uint32_t region_count() const { return count(Count::kRegions); }
  [[nodiscard]] std::string_view region_name(std::uint32_t r) const;
  [[nodiscard]] RegionId region_global(std::uint32_t r) const;
  [[nodiscard]] float region_x(std::uint32_t r) const;
  [[nodiscard]] float region_y(std::uint32_t r) const;
  [[nodiscard]] PropSet region_labels(std::uint32_t r) const;

  // FTS (CSR over local regions, self-loops included) and border edges.
  [[nodiscard]] std::uint32_t fts_edge_count() const { return count(Count::kFtsEdges); }
  [[nodiscard]] std::uint32_t fts_begin(std::uint32_t r) const;
  [[nodiscard]] std::uint32_t fts_end(std::uint32_t r) const { return fts_begin(r + 1); }
  [[nodiscard]] std::uint32_t fts_target(std::uint32_t e) const;
  [[nodiscard]] float fts_weight(std::uint32_t e) const;
  [[nodiscard]] std::uint32_t border_edge_count() const { return count(Count::kBorderEdges); }
  [[nodiscard]] std::uint32_t border_from(std::uint32_t i) const;
  [[nodiscard]] RegionId border_to_global(std::uint32_t i) const;
  [[nodiscard]] float border_weight(std::uint32_t i) const;

  // NBA (CSR over states; each edge owns a range of cubes, its guard).
  [[nodiscard]] std::uint32_t buchi_state_count() const { return count(Count::kBuchiStates); }
  [[nodiscard]] std::uint32_t buchi_initial() const { return buchi_initial_; }
  [[nodiscard]] bool buchi_accepting(std::uint32_t q) const;
  [[nodiscard]] std::uint32_t buchi_edge_count() const { return count(Count::kBuchiEdges); }
  [[nodiscard]] std::uint32_t buchi_begin(std::uint32_t q) const;
  [[nodiscard]] std::uint32_t buchi_end(std::uint32_t q) const { return buchi_begin(q + 1); }
  [[nodiscard]] std::uint32_t buchi_target(std::uint32_t e) const;
  [[nodiscard]] std::uint32_t guard_begin(std::uint32_t e) const;
  [[nodiscard]] std::uint32_t guard_end(std::uint32_t e) const { return guard_begin(e + 1); }
  [[nodiscard]] std::uint32_t cube_count() const { return count(Count::kCubes); }
  [[nodiscard]] Cube cube(std::uint32_t i) const;

  // Product C_n with couple-edges (CSR over product states).
  [[nodiscard]] std::uint32_t product_state_count() const { return count(Count::kProductStates); }
  [[nodiscard]] std::uint32_t state_region(std::uint32_t s) const;
  [[nodiscard]] std::uint32_t state_buchi(std::uint32_t s) const;
  [[nodiscard]] bool accepting(std::uint32_t s) const;
  [[nodiscard]] std::uint32_t product_edge_count() const { return count(Count::kProductEdges); }
  [[nodiscard]] std::uint32_t product_begin(std::uint32_t s) const;
  [[nodiscard]] std::uint32_t product_end(std::uint32_t s) const { return product_begin(s + 1); }
  [[nodiscard]] std::uint32_t product_target(std::uint32_t e) const;
  [[nodiscard]] float product_weight(std::uint32_t e) const;
  // Index into the requirement table, or planner::kNoRequirement for an ordinary edge.
  [[nodiscard]] std::uint8_t product_requirement(std::uint32_t e) const;
  [[nodiscard]] std::uint32_t requirement_count() const { return count(Count::kRequirements); }
  [[nodiscard]] PropSet requirement(std::uint32_t i) const;

  // Agents of the group and their start states.
  [[nodiscard]] std::uint32_t start_count() const { return count(Count::kStarts); }
  [[nodiscard]] std::uint32_t start_agent_index(std::uint32_t i) const;
  [[nodiscard]] std::string_view start_agent_name(std::uint32_t i) const;
  [[nodiscard]] std::uint32_t start_state(std::uint32_t i) const;

 private:
  ImageView() = default;
  [[nodiscard]] Status read_layout();
  [[nodiscard]] Status check_strings() const;
  [[nodiscard]] Status check_workspace() const;
  [[nodiscard]] Status check_buchi() const;
  [[nodiscard]] Status check_product() const;
  [[nodiscard]] Status check_csr(Section offsets, std::uint32_t nodes, std::uint32_t edges) const;
  [[nodiscard]] Status check_bit_padding(Section bits, std::uint32_t n) const;

  [[nodiscard]] std::uint32_t uint_at(Section s, std::uint32_t i) const;
  [[nodiscard]] std::uint64_t u64_at(Section s, std::uint32_t i) const;
  [[nodiscard]] float float_at(Section s, std::uint32_t i) const;
  [[nodiscard]] bool bit_at(Section s, std::uint32_t i) const;
  [[nodiscard]] std::string_view string_at(std::uint32_t k) const;

  const std::uint8_t* base_ = nullptr;
  std::uint32_t size_ = 0;
  std::array<SectionInfo, kSectionCount> sections_{};
  std::array<std::uint32_t, kCountCount> counts_{};
  std::uint32_t group_index_ = 0;
  float speed_ = 0.0f;
  std::int32_t importance_ = 0;
  std::uint32_t buchi_initial_ = 0;
  PropSet remote_ = 0;
  std::uint32_t workspace_regions_ = 0;
};

// CRC-32 of an image as its header stores it: over all bytes, the CRC field read as zero.
[[nodiscard]] std::uint32_t image_checksum(std::span<const std::uint8_t> image);

// Writes the product's edges, in CSR order, to the first product_edge_count() entries of `out`.
// kCapacityExceeded when `out` is shorter.
[[nodiscard]] Status product_edges(const ImageView& image, std::span<planner::EdgeInput> out);

// Fills the planner graph with the image's product. `scratch` holds the edge list while the
// graph is built (at least product_edge_count() entries; static storage in the firmware), so
// no allocation happens. kCapacityExceeded when the graph or the scratch buffer is too small.
template <std::size_t kV, std::size_t kE>
[[nodiscard]] Status load_product(const ImageView& image, std::span<planner::EdgeInput> scratch,
                                  planner::StaticGraph<kV, kE>& out) {
  const std::uint32_t n = image.product_state_count();
  const std::uint32_t m = image.product_edge_count();
  if (n > kV || m > kE || m > scratch.size()) return Status::kCapacityExceeded;
  COUPLET_TRY(product_edges(image, scratch));
  return out.build(n, scratch.first(m));
}

}  // namespace couplet::image
