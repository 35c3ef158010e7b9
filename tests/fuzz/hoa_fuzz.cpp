// libFuzzer harness for the HOA reader (read_hoa). Bad input must be a UserError; anything else
// thrown escapes and libFuzzer reports it. An automaton the reader accepts must be well formed
// (edge targets and guard bits in range), and must round-trip: writing it and reading it back
// gives the same text again.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "host/automata/hoa.h"
#include "host/util/error.h"
#include "tests/fuzz/require.h"

using namespace couplet;
using namespace couplet::automata;
using couplet::fuzz::require;

namespace {

void check(const Buchi& b) {
  require(b.edges.size() == b.state_count());
  require(b.state_count() == 0 || b.initial < b.state_count());
  require(b.props.size() <= 64);
  const std::uint64_t used =
      b.props.size() == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << b.props.size()) - 1;
  for (const auto& out : b.edges) {
    for (const BuchiEdge& e : out) {
      require(e.target < b.state_count());
      for (const Cube& c : e.guard) require(((c.pos | c.neg) & ~used) == 0);
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  Buchi b;
  try {
    b = read_hoa(text);
  } catch (const UserError&) {
    return 0;
  }
  check(b);
  const std::string once = write_hoa(b);
  const Buchi again = read_hoa(once);  // a UserError here escapes: the writer's text is refused
  check(again);
  require(write_hoa(again) == once);
  return 0;
}
