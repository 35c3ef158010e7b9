#include "firmware/boot/embedded.h"

namespace couplet::firmware {
namespace {

// Initialised data, so the whole block is stored in the binary's file image and can be patched.
struct alignas(64) Block {
  unsigned char bytes[deploy::kBlockBytes];
};

constexpr Block make_block() {
  Block b{};
  for (std::size_t i = 0; i < deploy::kMarkerBytes; ++i) b.bytes[i] = deploy::kMarker[i];
  return b;
}

// volatile reads keep the compiler from folding the (still unpatched) contents at build time.
[[gnu::used]] volatile Block g_block = make_block();

}  // namespace

std::span<const std::uint8_t> embedded_record() {
  const auto* base = const_cast<const unsigned char*>(g_block.bytes);
  return {reinterpret_cast<const std::uint8_t*>(base) + deploy::kMarkerBytes,
          deploy::kBlockBytes - deploy::kMarkerBytes};
}

Result<deploy::DeploymentView> load_embedded() {
  const auto record = embedded_record();
  bool any = false;
  for (std::size_t i = 0; i < 16 && !any; ++i) any = record[i] != 0;
  if (!any) return Status::kNotFound;
  return deploy::DeploymentView::from_bytes(record);
}

}  // namespace couplet::firmware
