#include "host/build/task.h"

#include "host/automata/translate.h"

namespace couplet::build {

automata::Buchi task_automaton(const scenario::Group& g) {
  if (g.automaton) return g.automaton->buchi;
  return automata::translate(g.task);
}

}  // namespace couplet::build
