// CRC-32 (IEEE 802.3, reflected, polynomial 0xEDB88320) for model images.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace couplet {

// Continues a CRC: pass the previous result as `crc` (0 to start).
[[nodiscard]] std::uint32_t crc32(std::span<const std::uint8_t> bytes, std::uint32_t crc = 0);

}  // namespace couplet
