#include "host/automata/translate.h"

#include <unordered_map>

#include "host/automata/degeneralize.h"
#include "host/automata/reduce.h"
#include "host/ltl/nnf.h"
#include "host/ltl/simplify.h"
#include "host/util/error.h"

namespace couplet::automata {

using ltl::Formula;
using ltl::Op;

PropSet positive_only(Formula f, const std::vector<std::string>& props) {
  const Formula g = ltl::nnf(f);
  std::unordered_map<std::string, int> bit;
  for (std::size_t i = 0; i < props.size(); ++i) bit.emplace(props[i], static_cast<int>(i));
  PropSet all = props.size() >= 64 ? ~PropSet{0} : (PropSet{1} << props.size()) - 1;
  PropSet negative = 0;
  for (Formula s : ltl::subformulas(g))
    if (s.is(Op::kNot) && s[0].is(Op::kAp)) {
      auto it = bit.find(s[0].name());
      if (it != bit.end()) negative |= PropSet{1} << it->second;
    }
  return all & ~negative;
}

Buchi translate(Formula f, const std::vector<std::string>& props, const TranslateOptions& options) {
  if (props.size() > static_cast<std::size_t>(kMaxPropositions))
    throw UserError("too many atomic propositions: at most " + std::to_string(kMaxPropositions) +
                    " are supported, the formula has " + std::to_string(props.size()));
  const Formula g = options.simplify ? ltl::simplify(f) : ltl::nnf(f);
  const PropSet monotone = positive_only(g, props);
  logic::BddManager bdd(static_cast<int>(props.size()));
  Tgba tgba = gastin_oddoux(g, props, bdd, options.limits);
  if (options.reduce) tgba = reduce_tgba(tgba, monotone);
  Tgba sba = degeneralize(tgba);
  if (options.reduce)
    sba = reduce_sba(sba, monotone);
  else
    sba = sba_filter(sba);
  return to_buchi(sba, props);
}

Buchi translate(const ltl::ParseResult& parsed, const TranslateOptions& options) {
  if (!parsed.ok())
    throw UserError("invalid formula: " + ltl::format_error(parsed.errors.front(), parsed.text));
  return translate(parsed.formula, parsed.props, options);
}

Buchi translate(std::string_view text, const TranslateOptions& options) {
  ltl::Arena arena;
  const ltl::ParseResult parsed = ltl::parse(text, arena);
  return translate(parsed, options);
}

}  // namespace couplet::automata
