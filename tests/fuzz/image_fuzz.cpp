// libFuzzer harness for the model image reader (ImageView::from_bytes). The total size field is
// set to the input's size and the CRC recomputed with image_checksum, so that mutations reach
// the validator instead of stopping at the checksum. An accepted image must keep the reader's
// promise that every accessor index below its count is safe: the harness reads every field of
// every table (ASan checks the reads), traps when a stored index is out of its range, and loads
// the product's edge list as the firmware does.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

#include "shared/core/capacity.h"
#include "shared/image/format.h"
#include "shared/image/reader.h"
#include "shared/planner/graph.h"
#include "tests/fuzz/require.h"

using namespace couplet;
using namespace couplet::image;
using couplet::fuzz::require;

namespace {

void store32(std::vector<std::uint8_t>& b, std::size_t at, std::uint32_t v) {
  for (std::size_t i = 0; i < 4; ++i) b[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
}

void fix_up(std::vector<std::uint8_t>& b) {
  if (b.size() < kHeaderSize) return;
  store32(b, kTotalSizeOffset, static_cast<std::uint32_t>(b.size()));
  store32(b, kCrcOffset, image_checksum(b));
}

void check_strings(const ImageView& v) {
  std::size_t n = v.group_name().size() + v.task().size();
  for (std::uint32_t i = 0; i < v.prop_count(); ++i) n += v.prop_name(i).size();
  for (std::uint32_t r = 0; r < v.region_count(); ++r) n += v.region_name(r).size();
  for (std::uint32_t i = 0; i < v.start_count(); ++i) n += v.start_agent_name(i).size();
  require(n <= v.size_bytes());
}

void check_workspace(const ImageView& v) {
  const std::uint32_t regions = v.region_count();
  for (std::uint32_t i = 0; i < v.prop_count(); ++i) require(v.prop_global(i) < 64);
  for (std::uint32_t r = 0; r < regions; ++r) {
    require(v.region_global(r) < v.workspace_regions());
    (void)v.region_x(r);
    (void)v.region_y(r);
    (void)v.region_labels(r);
    require(v.fts_begin(r) <= v.fts_end(r) && v.fts_end(r) <= v.fts_edge_count());
    for (std::uint32_t e = v.fts_begin(r); e < v.fts_end(r); ++e) {
      require(v.fts_target(e) < regions);
      require(v.fts_weight(e) >= 0.0f);
    }
  }
  for (std::uint32_t i = 0; i < v.border_edge_count(); ++i) {
    require(v.border_from(i) < regions);
    require(v.border_to_global(i) < v.workspace_regions());
    require(v.border_weight(i) >= 0.0f);
  }
}

void check_buchi(const ImageView& v) {
  const std::uint32_t states = v.buchi_state_count();
  require(states == 0 || v.buchi_initial() < states);
  for (std::uint32_t q = 0; q < states; ++q) {
    (void)v.buchi_accepting(q);
    require(v.buchi_begin(q) <= v.buchi_end(q) && v.buchi_end(q) <= v.buchi_edge_count());
    for (std::uint32_t e = v.buchi_begin(q); e < v.buchi_end(q); ++e) {
      require(v.buchi_target(e) < states);
      require(v.guard_begin(e) <= v.guard_end(e) && v.guard_end(e) <= v.cube_count());
      for (std::uint32_t c = v.guard_begin(e); c < v.guard_end(e); ++c) (void)v.cube(c);
    }
  }
}

void check_product(const ImageView& v) {
  const std::uint32_t states = v.product_state_count();
  for (std::uint32_t s = 0; s < states; ++s) {
    require(v.state_region(s) < v.region_count());
    require(v.state_buchi(s) < v.buchi_state_count());
    (void)v.accepting(s);
    require(v.product_begin(s) <= v.product_end(s) && v.product_end(s) <= v.product_edge_count());
    for (std::uint32_t e = v.product_begin(s); e < v.product_end(s); ++e) {
      require(v.product_target(e) < states);
      require(v.product_weight(e) >= 0.0f);
      const std::uint8_t q = v.product_requirement(e);
      require(q == planner::kNoRequirement || q < v.requirement_count());
    }
  }
  for (std::uint32_t i = 0; i < v.requirement_count(); ++i) (void)v.requirement(i);
  for (std::uint32_t i = 0; i < v.start_count(); ++i) {
    require(v.start_state(i) < states);
    require(v.start_agent_index(i) < kMaxAgents);
  }
  std::vector<planner::EdgeInput> edges(v.product_edge_count());
  require(product_edges(v, edges) == Status::kOk);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::uint8_t> b(data, data + size);  // heap: ASan sees a read past the end
  fix_up(b);
  const Result<ImageView> v = ImageView::from_bytes(b);
  if (!v.ok()) return 0;
  require(v->size_bytes() == b.size());
  check_strings(*v);
  check_workspace(*v);
  check_buchi(*v);
  check_product(*v);
  return 0;
}
