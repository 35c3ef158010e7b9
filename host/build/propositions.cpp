#include "host/build/propositions.h"

#include <algorithm>

#include "host/ltl/atoms.h"
#include "host/ltl/formula.h"
#include "host/ltl/parser.h"
#include "host/util/error.h"

namespace couplet::build {
namespace {

bool labels_any(const scenario::Scenario& s, const std::vector<scenario::RegionId>& regions,
                const std::string& prop) {
  for (scenario::RegionId r : regions) {
    const auto& labels = s.workspace.regions[r].labels;
    if (std::find(labels.begin(), labels.end(), prop) != labels.end()) return true;
  }
  return false;
}

std::string where(const scenario::Scenario& s, std::size_t g) {
  return (s.path.empty() ? std::string("scenario") : s.path) + ": /groups/" + std::to_string(g) +
         (s.groups[g].automaton ? "/task_hoa" : "/task");
}

std::string labels_nothing(const std::string& prop) {
  return "proposition '" + prop + "' labels no region of any group's partial workspace";
}

std::string negative_remote(const scenario::Scenario& s, std::size_t g, const std::string& prop,
                            const char* form) {
  return "remote proposition '" + prop + "' (it labels only regions outside group '" +
         s.groups[g].name +
         "''s partial workspace) occurs negatively; remote propositions may only "
         "occur positively " +
         form;
}

// One proposition of group g's task: true when local; `fail` throws for one that labels nothing
// or a remote one that occurs negatively.
template <typename Fail>
bool is_local(const scenario::Scenario& s, std::size_t g, const std::string& prop, bool negative,
              const Fail& fail) {
  const bool local = labels_any(s, s.groups[g].regions, prop);
  bool elsewhere = false;
  for (std::size_t h = 0; h < s.groups.size() && !elsewhere; ++h)
    elsewhere = h != g && labels_any(s, s.groups[h].regions, prop);
  if (!local && !elsewhere) fail(labels_nothing(prop), false);
  if (!local && negative) fail("", true);
  return local;
}

void add(TaskPropositions& out, bool local, const std::string& prop) {
  auto& list = local ? out.local : out.remote;
  if (std::find(list.begin(), list.end(), prop) == list.end()) list.push_back(prop);
}

// An HOA task: every AP: name is a proposition; a remote one must not occur under '!' in a label.
void classify_automaton(const scenario::Scenario& s, std::size_t g, TaskPropositions& out) {
  const automata::HoaAutomaton& a = *s.groups[g].automaton;
  for (std::size_t i = 0; i < a.buchi.props.size(); ++i) {
    const std::string& prop = a.buchi.props[i];
    const auto fail = [&](const std::string& what, bool negative) {
      const automata::HoaPosition at = negative ? *a.negated_at[i] : a.ap_at[i];
      throw UserError(where(s, g) + ": " + s.groups[g].task_hoa + ":" + std::to_string(at.line) +
                      ":" + std::to_string(at.column) + ": " +
                      (negative ? negative_remote(s, g, prop, "in the labels") : what));
    };
    add(out, is_local(s, g, prop, a.negated_at[i].has_value(), fail), prop);
  }
}

}  // namespace

std::vector<TaskPropositions> classify_propositions(const scenario::Scenario& s) {
  std::vector<TaskPropositions> out(s.groups.size());
  for (std::size_t g = 0; g < s.groups.size(); ++g) {
    if (s.groups[g].automaton) {
      classify_automaton(s, g, out[g]);
      continue;
    }
    ltl::Arena arena;
    const ltl::ParseResult parsed = ltl::parse(s.groups[g].task, arena);
    if (!parsed.ok())
      throw UserError(where(s, g) + ": " + ltl::format_error(parsed.errors.front(), parsed.text));
    for (const ltl::AtomOccurrence& occ : ltl::atom_occurrences(parsed)) {
      const auto fail = [&](const std::string& what, bool negative) {
        throw UserError(
            where(s, g) + ": " +
            ltl::format_error(
                {negative ? negative_remote(s, g, occ.name, "in negation normal form") : what,
                 occ.column, ""},
                parsed.text));
      };
      add(out[g], is_local(s, g, occ.name, occ.negative, fail), occ.name);
    }
  }
  return out;
}

}  // namespace couplet::build
