// Turns one group's ModelData into a model image (shared/image/format.h) and back, and reports
// what the image spends its bytes on, for `couplet build`.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "host/image/model_data.h"
#include "shared/image/format.h"
#include "shared/image/reader.h"

namespace couplet::image {

// Serialises `model`. Edges may come in any order: FTS, NBA and product edges are grouped by
// source (CSR), keeping their order within a source. Every integer table gets the narrowest
// width that holds its values.
// Throws UserError when a table exceeds a firmware capacity (shared/core/capacity.h), naming
// the group, the table, its size and the limit ("group g: product has 9000 states; the firmware
// holds at most 8192 (kMaxProductStates)"), or when a name contains a NUL byte.
// Throws std::invalid_argument when the model is inconsistent (an index past its table, a
// negative weight, ...): that is a bug in whatever built the model, not bad user input.
[[nodiscard]] std::vector<std::uint8_t> write_image(const ModelData& model);

struct SectionStats {
  std::string_view name;
  std::uint32_t count = 0;  // elements
  std::uint8_t width = 0;   // bytes per element
  std::uint32_t bytes = 0;
};

struct ImageStats {
  std::uint32_t header_bytes = 0;   // header and section table
  std::uint32_t padding_bytes = 0;  // alignment between and after sections
  std::array<SectionStats, kSectionCount> sections{};
  std::uint32_t total_bytes = 0;
};

[[nodiscard]] ImageStats image_stats(const ImageView& image);

// Decodes a validated image into host types; edges come back grouped by source.
// read_model_data(view of write_image(m)) == m whenever m's edges are already grouped by source
// and m.workspace_regions is set.
[[nodiscard]] ModelData read_model_data(const ImageView& image);

}  // namespace couplet::image
