#include "firmware/info/footprint.h"

namespace couplet::firmware {
namespace {
constexpr std::size_t kMaxEntries = 32;
FootprintEntry g_entries[kMaxEntries];
std::size_t g_count = 0;
}  // namespace

void register_footprint(const char* name, std::size_t bytes) {
  for (std::size_t i = 0; i < g_count; ++i)
    if (g_entries[i].name == name) {
      g_entries[i].bytes = bytes;
      return;
    }
  if (g_count < kMaxEntries) g_entries[g_count++] = {name, bytes};
}

std::size_t total_footprint() {
  std::size_t total = 0;
  for (std::size_t i = 0; i < g_count; ++i) total += g_entries[i].bytes;
  return total;
}

std::size_t footprint_count() {
  return g_count;
}

FootprintEntry footprint_entry(std::size_t i) {
  return i < g_count ? g_entries[i] : FootprintEntry{"", 0};
}

}  // namespace couplet::firmware
