// `couplet translate`: LTL formula(s) to Büchi automata, printed as HOA (default), a Spin never
// claim, DOT, JSON or one line of sizes.
#include <chrono>
#include <fstream>
#include <iostream>
#include <sstream>

#include "host/automata/dot.h"
#include "host/automata/hoa.h"
#include "host/automata/json.h"
#include "host/automata/never_claim.h"
#include "host/automata/translate.h"
#include "host/cli/command.h"
#include "host/util/error.h"
#include "host/util/text.h"

namespace couplet::cli {

namespace {

enum class Format { kHoa, kSpin, kDot, kJson, kStats };

struct Job {
  std::string text;
  std::string where;  // "FILE:LINE" in batch mode, empty for a single formula
  int line = 0;
};

// Translates one formula and prints it; returns the error message instead when it fails.
std::optional<std::string> run_one(const Job& job, Format format, bool batch,
                                   const automata::TranslateOptions& options) {
  ltl::Arena arena;
  const auto start = std::chrono::steady_clock::now();
  const ltl::ParseResult parsed = ltl::parse(job.text, arena);
  if (!parsed.ok()) return "invalid formula: " + ltl::format_error(parsed.errors.front(), job.text);
  automata::Buchi b;
  std::string claim;
  try {
    b = automata::translate(parsed, options);
    if (format == Format::kSpin) claim = automata::write_never_claim(b, job.text);
  } catch (const UserError& e) {
    return std::string(e.what());
  }
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  switch (format) {
    case Format::kHoa:
      std::cout << automata::write_hoa(b, job.text);
      break;
    case Format::kSpin:
      std::cout << claim;
      break;
    case Format::kDot:
      std::cout << automata::write_dot(b, job.text);
      break;
    case Format::kJson: {
      const nlohmann::json j = automata::to_json(b, job.text);
      std::cout << (batch ? j.dump() : j.dump(2)) << "\n";
      break;
    }
    case Format::kStats:
      std::cout << "states=" << b.state_count() << " edges=" << b.edge_count()
                << " accepting=" << b.accepting_count() << " props=" << b.props.size()
                << " time_ms=" << format_number(ms, 3);
      if (batch) std::cout << " line=" << job.line;
      std::cout << "\n";
      break;
  }
  return std::nullopt;
}

std::vector<Job> read_jobs(const std::string& file) {
  std::ifstream in;
  std::istream* src = &std::cin;
  if (file != "-") {
    in.open(file, std::ios::binary);
    if (!in) throw UserError("cannot read formula file '" + file + "'");
    src = &in;
  }
  std::vector<Job> jobs;
  std::string line;
  for (int n = 1; std::getline(*src, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::size_t first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    jobs.push_back(
        {line, (file == "-" ? std::string("<stdin>") : file) + ":" + std::to_string(n), n});
  }
  return jobs;
}

int run_translate(const Args& args) {
  po::options_description opts("options");
  opts.add_options()("formula", po::value<std::string>(), "the LTL formula (quote it)")(
      "file,F", po::value<std::string>(), "read formulas from FILE, one per line ('-': stdin)")(
      "hoa", "HOA v1 output (the default)")(
      "spin",
      "a Spin never claim accepting the formula, laid out as ltl2ba prints it (give it "
      "the negated property, as with spin -f / ltl2ba -f)")("dot", "Graphviz DOT output")(
      "json", "JSON output (one object per line with -F)")(
      "stats", "one line: states, edges, accepting states, propositions, time")(
      "no-simplify", "translate the formula as written (no rewriting)")(
      "no-reduce", "skip the simulation and component reductions");
  po::positional_options_description pos;
  pos.add("formula", 1);
  const auto vm = parse_args(
      "couplet translate 'FORMULA' [--hoa|--spin|--dot|--json|--stats]  |  couplet translate -F "
      "FILE",
      "Translates LTL (Spin, Spot or ltl2ba syntax) to a state-based Büchi automaton.\n"
      "Blank lines and lines starting with # are skipped in FILE.",
      opts, pos, args);
  if (!vm) return kExitOk;
  Format format = Format::kHoa;
  int chosen = 0;
  for (auto [name, f] : {std::pair{"hoa", Format::kHoa}, std::pair{"spin", Format::kSpin},
                         std::pair{"dot", Format::kDot}, std::pair{"json", Format::kJson},
                         std::pair{"stats", Format::kStats}})
    if (vm->count(name)) {
      format = f;
      ++chosen;
    }
  if (chosen > 1) throw UserError("choose one of --hoa, --spin, --dot, --json and --stats");
  const bool has_formula = vm->count("formula") > 0, has_file = vm->count("file") > 0;
  if (has_formula == has_file)
    throw UserError(has_formula
                        ? "give either a formula or -F FILE, not both"
                        : "missing formula (usage: couplet translate 'FORMULA' or -F FILE)");
  automata::TranslateOptions options;
  options.simplify = vm->count("no-simplify") == 0;
  options.reduce = vm->count("no-reduce") == 0;

  if (has_formula) {
    const Job job{(*vm)["formula"].as<std::string>(), "", 0};
    if (auto error = run_one(job, format, false, options)) throw UserError(*error);
    return kExitOk;
  }
  int failures = 0;
  for (const Job& job : read_jobs((*vm)["file"].as<std::string>())) {
    if (auto error = run_one(job, format, true, options)) {
      std::cout.flush();
      std::cerr << "couplet translate: " << job.where << ": " << *error << "\n";
      ++failures;
    }
  }
  return failures > 0 ? kExitUsage : kExitOk;
}

const bool translate_registered = register_command(
    {"translate", "translate LTL formulas to Büchi automata (HOA, Spin never claim, DOT, JSON)",
     &run_translate});

}  // namespace

}  // namespace couplet::cli
