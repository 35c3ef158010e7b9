// Reads an input file (scenario, map) whole, refusing what cannot be a config: missing files,
// directories, devices and FIFOs (opening one could block forever) and files above a size limit.
#pragma once

#include <cstddef>
#include <string>

namespace couplet::scenario {

inline constexpr std::size_t kMaxInputBytes = std::size_t{64} << 20;  // 64 MiB

// Throws UserError "<what> 'path': reason" when the file cannot be read.
[[nodiscard]] std::string read_input_file(const std::string& path, const std::string& what,
                                          std::size_t max_bytes = kMaxInputBytes);

// 1-based line and column (in UTF-8 code points) of byte `offset` of `text`.
struct TextPosition {
  std::size_t line = 1;
  std::size_t column = 1;
};
[[nodiscard]] TextPosition position_of(const std::string& text, std::size_t offset);

}  // namespace couplet::scenario
