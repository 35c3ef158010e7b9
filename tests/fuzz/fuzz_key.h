// The key the fuzz harness and its seed corpus share, so seeded frames authenticate.
#pragma once

#include "shared/wire/frame.h"

namespace couplet::wire {

inline const Key& fuzz_key() {
  static const Key k = [] {
    Key key;
    for (std::size_t i = 0; i < key.bytes.size(); ++i)
      key.bytes[i] = static_cast<std::uint8_t>(0xA5 ^ i);
    return key;
  }();
  return k;
}

}  // namespace couplet::wire
