// The key the fuzz harness and its seed corpus share, so seeded frames authenticate.
#pragma once

#include <array>

#include "shared/wire/frame.h"
#include "shared/wire/handshake.h"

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

// Fixed X25519 key pairs (static and ephemeral) for driving the handshake.
inline const std::array<KeyPair, 3>& fuzz_keys() {
  static const std::array<KeyPair, 3> keys = [] {
    std::array<KeyPair, 3> out{};
    for (std::size_t k = 0; k < out.size(); ++k) {
      for (std::size_t i = 0; i < kSecretKeySize; ++i)
        out[k].secret_key.bytes[i] = static_cast<std::uint8_t>(0x3C + 17 * k + i);
      const Result<PublicKey> pk = public_key_of(out[k].secret_key);
      if (pk.ok()) out[k].public_key = *pk;
    }
    return out;
  }();
  return keys;
}

}  // namespace couplet::wire
