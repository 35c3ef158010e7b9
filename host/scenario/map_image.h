// The occupancy image of a ROS map: binary (P5) or plain (P2) PGM read here, PNG through libpng,
// as 8-bit channels per pixel, row 0 at the top as the file stores it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace couplet::scenario {

// Bounds that keep a bad header from asking for gigabytes.
inline constexpr int kMaxImageSide = 32768;
inline constexpr std::size_t kMaxImagePixels = std::size_t{1} << 25;

struct MapImage {
  int width = 0;
  int height = 0;
  int channels = 1;                // 1 gray, 2 gray + alpha, 3 RGB, 4 RGBA
  std::vector<std::uint8_t> data;  // height × width × channels, row 0 at the top

  [[nodiscard]] bool has_alpha() const { return channels == 2 || channels == 4; }
  [[nodiscard]] const std::uint8_t* pixel(int row, int col) const {
    return data.data() + (static_cast<std::size_t>(row) * static_cast<std::size_t>(width) +
                          static_cast<std::size_t>(col)) *
                             static_cast<std::size_t>(channels);
  }
};

// PGM from its bytes (16-bit samples and other maxvals are scaled to 0–255). Throws UserError
// "path: what was expected".
[[nodiscard]] MapImage parse_pgm(const std::string& bytes, const std::string& path_for_messages);

// Reads a PGM or PNG file, told apart by its first bytes. Throws UserError naming the file.
[[nodiscard]] MapImage read_map_image(const std::string& path);

}  // namespace couplet::scenario
