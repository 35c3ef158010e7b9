#include "host/verify/text.h"

#include "host/util/text.h"

namespace couplet::verify {

std::string state_text(const scenario::Scenario& s, scenario::RegionId r, std::uint32_t q) {
  return s.workspace.regions[r].id + ":q" + std::to_string(q);
}

std::string props_text(PropSet set, const std::vector<std::string>& names) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < names.size(); ++i)
    if (set & (PropSet{1} << i)) out.push_back(names[i]);
  std::string text = "{";  // appended: see couplet::numbered()
  text += join(out, ", ");
  text += "}";
  return text;
}

std::string guard_text(const std::vector<Cube>& guard, const std::vector<std::string>& names) {
  std::vector<std::string> cubes;
  for (const Cube& c : guard) {
    std::vector<std::string> lits;
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (c.pos & (PropSet{1} << i)) lits.push_back(names[i]);
      if (c.neg & (PropSet{1} << i)) lits.push_back("!" + names[i]);
    }
    cubes.push_back(lits.empty() ? "true" : join(lits, " & "));
  }
  return cubes.empty() ? "false" : join(cubes, " | ");
}

}  // namespace couplet::verify
