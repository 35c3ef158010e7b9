// `couplet bench translate`: automaton sizes and translation times on the standard pattern
// formulas (with the sizes ltl2ba and Spot give), Holeček et al.'s and Pelánek's patterns, the
// nested-X chain, seeded random formulas (and their negations), the depot tasks and G F p1 & ....
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

#include "host/automata/translate.h"
#include "host/cli/bench.h"
#include "host/ltl/patterns.h"
#include "host/ltl/printer.h"
#include "host/ltl/random.h"
#include "host/util/error.h"

namespace couplet::cli {

namespace {

struct Entry {
  std::string set;
  std::string formula;
  std::optional<int> ltl2ba;
  std::optional<int> spot;
  std::size_t states = 0;
  std::size_t edges = 0;
  double median_us = 0;
  bool refused = false;  // too large to translate
};

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

// Repeats the translation until `budget_ms` has passed (at least 5 times) and keeps the median.
void measure(Entry& e, double budget_ms) {
  std::vector<double> times;
  double total = 0;
  const std::size_t runs = budget_ms > 0 ? 5 : 1;
  while (times.size() < runs || (total < budget_ms * 1000 && times.size() < 2000)) {
    const auto t0 = std::chrono::steady_clock::now();
    automata::Buchi b;
    try {
      b = automata::translate(e.formula);
    } catch (const UserError&) {
      e.refused = true;
      return;
    }
    const double us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    times.push_back(us);
    total += us;
    e.states = b.state_count();
    e.edges = b.edge_count();
  }
  e.median_us = median(times);
}

std::vector<Entry> read_patterns(const std::string& path) {
  std::ifstream in(path);
  if (!in)
    throw UserError("cannot read the pattern file '" + path +
                    "' (run from the repository root, or pass --patterns FILE)");
  std::vector<Entry> out;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cols;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, '\t');) cols.push_back(c);
    if (n == 1 && !cols.empty() && cols[0] == "set") continue;  // header
    if (cols.size() < 4)
      throw UserError(path + ":" + std::to_string(n) +
                      ": expected 4 tab-separated columns (set, formula, ltl2ba, spot)");
    Entry e;
    e.set = cols[0];
    e.formula = cols[1];
    try {
      e.ltl2ba = std::stoi(cols[2]);
      e.spot = std::stoi(cols[3]);
    } catch (const std::exception&) {
      throw UserError(path + ":" + std::to_string(n) + ": state counts must be integers");
    }
    out.push_back(std::move(e));
  }
  return out;
}

const char* const kDepot[] = {
    "[]<> g && [](g -> <> r) && [] !b",
    "[]<> t1 && []<> t2 && []<> t3 && []<> t4 && []<> t5 && []<> t6 && [] !b",
    "[]<> g && [](g -> <> r) && [] !b && [](!d U (o && o2))",
};
const int kDepotLtl2ba[] = {4, 7, 7};

std::string cell(std::optional<int> v) {
  return v ? std::to_string(*v) : "-";
}

void print_row(const std::string& name, const std::vector<const Entry*>& rows) {
  std::size_t states = 0, edges = 0;
  int over_ltl2ba = 0, over_spot = 0;
  std::optional<int> ltl2ba = 0, spot = 0;
  std::vector<double> times;
  for (const Entry* e : rows) {
    states += e->states;
    edges += e->edges;
    if (e->ltl2ba && static_cast<int>(e->states) > *e->ltl2ba) ++over_ltl2ba;
    if (e->spot && static_cast<int>(e->states) > *e->spot) ++over_spot;
    ltl2ba = (ltl2ba && e->ltl2ba) ? std::optional<int>(*ltl2ba + *e->ltl2ba) : std::nullopt;
    spot = (spot && e->spot) ? std::optional<int>(*spot + *e->spot) : std::nullopt;
    times.push_back(e->median_us);
  }
  const bool have_spot = spot.has_value();
  int refused = 0;
  for (const Entry* e : rows) refused += e->refused ? 1 : 0;
  std::printf("%-10s %8zu %7zu %7zu %8s %6s %7s %5s %10.1f %7d\n", name.c_str(), rows.size(),
              states, edges, cell(ltl2ba ? std::optional<int>(over_ltl2ba) : std::nullopt).c_str(),
              have_spot ? std::to_string(over_spot).c_str() : "-", cell(ltl2ba).c_str(),
              cell(spot).c_str(), median(times), refused);
}

int run_bench_translate(const Args& args) {
  po::options_description opts("options");
  opts.add_options()("patterns",
                     po::value<std::string>()->default_value("configs/bench/ltl-patterns.tsv"),
                     "the pattern table (set, formula, ltl2ba states, Spot states)")(
      "budget-ms", po::value<double>()->default_value(20.0),
      "time spent repeating each formula for its median")(
      "random", po::value<int>()->default_value(500),
      "random formulas (tree size 10-35 over p0..p4), each translated with its negation")(
      "seed", po::value<std::uint64_t>()->default_value(2026), "seed of the random formulas")(
      "verbose,v", "print every formula with its size and the reference sizes");
  const auto vm = parse_args("couplet bench translate [--patterns FILE]",
                             "Translates the pattern formulas, Holeček et al.'s and Pelánek's "
                             "patterns, the nested-X chain (depth 1..10), seeded random formulas "
                             "and their negations, the depot tasks and G F p1 & ... & "
                             "G F pn (n = 1..8); prints sizes against ltl2ba and Spot and median "
                             "times per formula.",
                             opts, {}, args);
  if (!vm) return kExitOk;
  const double budget = (*vm)["budget-ms"].as<double>();
  std::vector<Entry> entries = read_patterns((*vm)["patterns"].as<std::string>());
  for (int i = 0; i < 3; ++i)
    entries.push_back({"depot", kDepot[i], kDepotLtl2ba[i], {}, 0, 0, 0, false});
  for (int n = 1; n <= 8; ++n) {
    std::string f;
    for (int i = 1; i <= n; ++i)
      f += (i > 1 ? " && " : "") + std::string("G F p") + std::to_string(i);
    entries.push_back({"gf", f, n + 1, {}, 0, 0, 0, false});
  }
  const std::size_t timed = entries.size();
  for (const ltl::FormulaFamily& fam :
       {ltl::hkrss_patterns(), ltl::pelanek_patterns(), ltl::nested_x_family(10)})
    for (const std::string& f : fam.formulas)
      entries.push_back({fam.name, f, {}, {}, 0, 0, 0, false});
  {
    ltl::Arena arena;
    const int count = (*vm)["random"].as<int>();
    if (count < 0) throw UserError("--random must not be negative");
    for (ltl::Formula f : ltl::random_formulas((*vm)["seed"].as<std::uint64_t>(), arena,
                                               ltl::numbered_props(5), count, 10, 35)) {
      entries.push_back({"random", ltl::to_string(f), {}, {}, 0, 0, 0, false});
      entries.push_back({"random", ltl::to_string(arena.make_not(f)), {}, {}, 0, 0, 0, false});
    }
  }
  // The families beyond the pattern table are sized with one translation each.
  {
    Progress progress("translating", entries.size());
    for (std::size_t i = 0; i < entries.size(); ++i) {
      measure(entries[i], i < timed ? budget : 0);
      progress.step();
    }
  }

  if (vm->count("verbose")) {
    for (const Entry& e : entries)
      std::printf("%-6s %4zu %4zu  ltl2ba %3s  spot %3s  %8.1f us  %s%s\n", e.set.c_str(), e.states,
                  e.edges, cell(e.ltl2ba).c_str(), cell(e.spot).c_str(), e.median_us,
                  e.formula.c_str(),
                  e.ltl2ba && static_cast<int>(e.states) > *e.ltl2ba ? "   [> ltl2ba]" : "");
    std::printf("\n");
  }
  std::printf("%-10s %8s %7s %7s %8s %6s %7s %5s %10s %7s\n", "set", "formulas", "states", "edges",
              ">ltl2ba", ">spot", "ltl2ba", "spot", "median_us", "refused");
  std::map<std::string, std::vector<const Entry*>> by_set;
  std::vector<const Entry*> patterns;
  std::vector<std::string> order;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const Entry& e = entries[i];
    if (!by_set.count(e.set)) order.push_back(e.set);
    by_set[e.set].push_back(&e);
    if (i < timed && e.set != "depot" && e.set != "gf") patterns.push_back(&e);
  }
  const auto extra = [](const std::string& s) {
    return s == "hkrss" || s == "p" || s == "xchain" || s == "random";
  };
  std::vector<const Entry*> families = patterns;
  for (const std::string& s : order)
    if (s != "depot" && s != "gf" && !extra(s)) print_row(s, by_set[s]);
  print_row("patterns", patterns);
  for (const char* s : {"hkrss", "p", "xchain"}) {
    print_row(s, by_set[s]);
    families.insert(families.end(), by_set[s].begin(), by_set[s].end());
  }
  print_row("families", families);
  print_row("random", by_set["random"]);
  print_row("depot", by_set["depot"]);
  print_row("gf", by_set["gf"]);
  std::printf("\ndepot tasks:\n");
  for (const Entry* e : by_set["depot"])
    std::printf("  %2zu states %3zu edges (ltl2ba %s) %8.1f us  %s\n", e->states, e->edges,
                cell(e->ltl2ba).c_str(), e->median_us, e->formula.c_str());
  return kExitOk;
}

const bool bench_translate_registered = register_benchmark(
    {"translate", "LTL to Büchi: sizes vs ltl2ba/Spot, median times", &run_bench_translate});

}  // namespace

}  // namespace couplet::cli
