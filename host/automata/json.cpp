#include "host/automata/json.h"

#include "host/automata/guard_text.h"

namespace couplet::automata {

nlohmann::json to_json(const Buchi& b, std::string_view formula) {
  nlohmann::json j;
  if (!formula.empty()) j["formula"] = std::string(formula);
  j["props"] = b.props;
  j["initial"] = b.initial;
  nlohmann::json states = nlohmann::json::array();
  for (std::size_t s = 0; s < b.state_count(); ++s) {
    nlohmann::json edges = nlohmann::json::array();
    for (const BuchiEdge& e : b.edges[s]) {
      nlohmann::json cubes = nlohmann::json::array();
      for (const Cube& c : e.guard) {
        nlohmann::json pos = nlohmann::json::array(), neg = nlohmann::json::array();
        for (std::size_t i = 0; i < b.props.size() && i < 64; ++i) {
          if ((c.pos >> i) & 1u) pos.push_back(b.props[i]);
          if ((c.neg >> i) & 1u) neg.push_back(b.props[i]);
        }
        cubes.push_back({{"pos", pos}, {"neg", neg}});
      }
      edges.push_back(
          {{"target", e.target}, {"guard", guard_text(e.guard, b.props)}, {"cubes", cubes}});
    }
    states.push_back(
        {{"id", s}, {"accepting", static_cast<bool>(b.accepting[s])}, {"edges", edges}});
  }
  j["states"] = states;
  return j;
}

}  // namespace couplet::automata
