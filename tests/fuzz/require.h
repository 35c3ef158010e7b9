// The harnesses' check: a broken invariant stops the fuzzer at once, with the input that broke
// it saved (a trap is a crash to libFuzzer, and it holds with NDEBUG).
#pragma once

namespace couplet::fuzz {

inline void require(bool condition) {
  if (!condition) __builtin_trap();
}

}  // namespace couplet::fuzz
