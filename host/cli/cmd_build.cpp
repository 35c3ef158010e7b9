// `couplet build SCENARIO -o DIR [--json]`: one model image per group (the NBA of its task, the
// product with couple-edges, the region and guard tables), with sizes and the firmware fit.
#include <filesystem>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>

#include "host/build/pipeline.h"
#include "host/cli/command.h"
#include "host/scenario/loader.h"
#include "host/util/error.h"
#include "host/util/text.h"
#include "shared/core/capacity.h"

namespace couplet::cli {
namespace {

using json = nlohmann::ordered_json;

int run_build(const Args& args) {
  po::options_description options("options");
  options.add_options()("scenario", po::value<std::string>()->required(), "scenario JSON file")(
      "output,o", po::value<std::string>()->required(), "directory for the images")(
      "json", "print the sizes as JSON");
  po::positional_options_description positional;
  positional.add("scenario", 1);
  const auto vm = parse_args(
      "couplet build SCENARIO -o DIR [--json]",
      "Translates every group's task, builds its product model with couple-edges (Algorithm 1) "
      "and writes one compact model image per group to DIR/<group>.img. Refuses (exit 2) a model "
      "that exceeds the firmware's capacities, naming the limit and the size needed.",
      options, positional, args);
  if (!vm) return kExitOk;
  const auto s = scenario::load_scenario((*vm)["scenario"].as<std::string>());
  for (const auto& w : s.warnings) std::cerr << "warning: " << w << "\n";
  const auto models = build::build_models(s);
  const std::string dir = (*vm)["output"].as<std::string>();
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw UserError(dir + ": cannot create directory: " + ec.message());

  json out = json::array();
  for (std::size_t g = 0; g < s.groups.size(); ++g) {
    const auto& gb = models.groups[g];
    const std::string path = (std::filesystem::path(dir) / (s.groups[g].name + ".img")).string();
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(gb.image.data()),
            static_cast<std::streamsize>(gb.image.size()));
    if (!f) throw UserError(path + ": cannot write");
    out.push_back({{"group", s.groups[g].name},
                   {"image", path},
                   {"nba",
                    {{"states", gb.nba.state_count()},
                     {"edges", gb.nba.edge_count()},
                     {"accepting", gb.nba.accepting_count()},
                     {"propositions", gb.nba.props.size()}}},
                   {"product",
                    {{"states", gb.product.state_count()},
                     {"edges", gb.product.edge_count()},
                     {"couple_edges", gb.product.couple_edge_count()},
                     {"accepting", gb.product.accepting_count()},
                     {"requirements", gb.product.requirements.size()}}},
                   {"image_bytes", gb.image.size()},
                   {"fits", true},
                   {"capacity", {{"states", kMaxProductStates}, {"edges", kMaxProductEdges}}},
                   {"translate_ms", gb.translate_seconds * 1e3},
                   {"product_ms", gb.product_seconds * 1e3}});
  }
  if (vm->count("json")) {
    std::cout << out.dump(2) << "\n";
    return kExitOk;
  }
  std::cout
      << "group        NBA (states/edges)  product (states/edges/couple)  image bytes  fits\n";
  for (const auto& g : out) {
    std::string name = g["group"];
    name.resize(std::max<std::size_t>(name.size(), 12), ' ');
    std::cout << name << " " << g["nba"]["states"].get<std::size_t>() << "/"
              << g["nba"]["edges"].get<std::size_t>() << "\t\t     "
              << g["product"]["states"].get<std::size_t>() << "/"
              << g["product"]["edges"].get<std::size_t>() << "/"
              << g["product"]["couple_edges"].get<std::size_t>() << "\t\t    "
              << g["image_bytes"].get<std::size_t>() << "\t ✓ (≤ " << kMaxProductStates
              << " states, " << kMaxProductEdges << " edges)\n";
  }
  std::cout << "images written to " << dir << "\n";
  return kExitOk;
}

const bool build_registered = register_command(
    {"build", "translate tasks, build product models and write model images", &run_build});

}  // namespace
}  // namespace couplet::cli
