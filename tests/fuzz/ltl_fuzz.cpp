// libFuzzer harness for the LTL parser (ltl::parse). Errors come back as values: each must name
// a column inside the text (or just past its end) with a caret line under it. A formula the
// parser accepts must respect the nesting bound, and printing it in Spot's syntax and parsing the
// print must give the same formula (the arena hash-conses, so the very same node).
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "host/ltl/formula.h"
#include "host/ltl/parser.h"
#include "host/ltl/printer.h"
#include "host/util/error.h"
#include "tests/fuzz/require.h"

using namespace couplet;
using namespace couplet::ltl;
using couplet::fuzz::require;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  Arena arena;
  const ParseResult r = parse(text, arena);
  if (!r.ok()) {
    require(r.formula.is_null());
    for (const ParseError& e : r.errors) {
      require(e.column >= 1 && static_cast<std::size_t>(e.column) <= size + 1);
      require(!e.message.empty() && !e.caret.empty() && e.caret.back() == '^');
      (void)format_error(e, text);
    }
    return 0;
  }
  require(!r.formula.is_null());
  require(r.formula.depth() <= kMaxDepth);
  require(r.props.size() <= static_cast<std::size_t>(kMaxPropositions));
  // Spot's syntax has every operator: the print parses back to the very same node.
  const ParseResult spot = parse(to_string(r.formula, Syntax::kSpot), arena);
  require(spot.ok() && spot.formula == r.formula);
  // Spin's lacks M and ^ (printed through U, && and <->): the print parses, and from there on
  // printing and parsing is a fixed point.
  // The rewrite of M repeats an operand, so nested M doubles the text per level: the printer
  // refuses text beyond kMaxPrintedBytes, and megabytes of it are not read back here (that would
  // measure the machine's memory, not the parser, which the Spot round trip covers).
  std::string spin_text;
  try {
    spin_text = to_string(r.formula, Syntax::kSpin);
  } catch (const couplet::UserError& e) {
    require(std::string_view(e.what()).find("too large to print") != std::string_view::npos);
    return 0;
  }
  if (spin_text.size() > (std::size_t{1} << 20)) return 0;
  const ParseResult spin = parse(spin_text, arena);
  require(spin.ok());
  const ParseResult spin2 = parse(to_string(spin.formula, Syntax::kSpin), arena);
  require(spin2.ok() && spin2.formula == spin.formula);
  return 0;
}
