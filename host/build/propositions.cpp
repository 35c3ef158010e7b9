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
         "/task";
}

}  // namespace

std::vector<TaskPropositions> classify_propositions(const scenario::Scenario& s) {
  std::vector<TaskPropositions> out(s.groups.size());
  for (std::size_t g = 0; g < s.groups.size(); ++g) {
    ltl::Arena arena;
    const ltl::ParseResult parsed = ltl::parse(s.groups[g].task, arena);
    if (!parsed.ok())
      throw UserError(where(s, g) + ": " + ltl::format_error(parsed.errors.front(), parsed.text));
    for (const ltl::AtomOccurrence& occ : ltl::atom_occurrences(parsed)) {
      const bool local = labels_any(s, s.groups[g].regions, occ.name);
      bool elsewhere = false;
      for (std::size_t h = 0; h < s.groups.size() && !elsewhere; ++h)
        elsewhere = h != g && labels_any(s, s.groups[h].regions, occ.name);
      if (!local && !elsewhere)
        throw UserError(where(s, g) + ": " +
                        ltl::format_error({"proposition '" + occ.name +
                                               "' labels no region of any group's partial "
                                               "workspace",
                                           occ.column, ""},
                                          parsed.text));
      if (!local && occ.negative)
        throw UserError(
            where(s, g) + ": " +
            ltl::format_error({"remote proposition '" + occ.name +
                                   "' (it labels only regions outside group '" + s.groups[g].name +
                                   "''s partial workspace) occurs negatively; remote propositions "
                                   "may only occur positively in negation normal form",
                               occ.column, ""},
                              parsed.text));
      auto& list = local ? out[g].local : out[g].remote;
      if (std::find(list.begin(), list.end(), occ.name) == list.end()) list.push_back(occ.name);
    }
  }
  return out;
}

}  // namespace couplet::build
