// Writing, validating and reading back model images; widths; capacities on write.
#include <doctest/doctest.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "host/image/image_writer.h"
#include "host/util/error.h"
#include "sample_models.h"
#include "shared/core/capacity.h"
#include "shared/core/region_id.h"
#include "shared/image/reader.h"
#include "shared/planner/graph.h"
#include "spec_checker.h"

using namespace couplet;
using namespace couplet::image;
using namespace couplet::image::testing;

namespace {

ImageView view_of(const std::vector<std::uint8_t>& bytes) {
  Result<ImageView> v = ImageView::from_bytes(bytes);
  REQUIRE_MESSAGE(v.ok(), to_string(v.status()));
  return *v;
}

std::string user_error_of(const ModelData& m) {
  try {
    (void)write_image(m);
  } catch (const UserError& e) {
    return e.what();
  }
  return "(no UserError)";
}

}  // namespace

TEST_CASE("a small image round-trips field for field") {
  const ModelData m = small_model();
  const std::vector<std::uint8_t> bytes = write_image(m);
  CHECK(spec_violation(bytes) == "");
  const ImageView v = view_of(bytes);
  CHECK(read_model_data(v) == m);

  // The accessors a planner uses, on the narrow fields in place.
  CHECK(v.group_name() == "collectors");
  CHECK(v.task() == "G(d -> (o & o2)) & GF t");
  CHECK(v.region_name(1) == "door");
  CHECK(v.prop_name(2) == "o2");
  CHECK(v.start_agent_name(1) == "c2");
  CHECK(v.remote() == (kO | kO2));
  CHECK(v.product_begin(1) == 2);
  CHECK(v.product_end(1) == 5);
  CHECK(v.product_target(4) == 2);
  CHECK(v.product_requirement(4) == 0);
  CHECK(v.requirement(v.product_requirement(4)) == (kO | kO2));
  CHECK(v.product_weight(4) == 1.25f);
  CHECK(v.cube(1) == Cube{kO | kO2, kT});
  CHECK(v.guard_begin(1) == 2);
  CHECK(v.guard_end(1) == 3);
  CHECK(v.accepting(3));
  CHECK_FALSE(v.accepting(2));
  CHECK(v.region_y(2) == 0.5f);
  CHECK(v.size_bytes() == bytes.size());
  CHECK(bytes.size() % kAlignment == 0);
  for (std::size_t i = 0; i < kSectionCount; ++i)
    CHECK(v.section(static_cast<Section>(i)).offset % kAlignment == 0);
}

TEST_CASE("a small model gets one-byte indices everywhere") {
  const ImageView v = view_of(write_image(small_model()));
  for (std::size_t i = 0; i < kSectionCount; ++i) {
    const Section s = static_cast<Section>(i);
    const std::uint8_t expected = kSectionSpecs[i].kind == Kind::kFloat32 ? 4
                                  : kSectionSpecs[i].kind == Kind::kU64   ? 8
                                                                          : 1;
    CAPTURE(kSectionSpecs[i].name);
    CHECK(v.section(s).width == expected);
  }
}

TEST_CASE("more than 255 states and regions widen the indices to u16") {
  const ModelData m = generated_model(600, 2);  // 1200 edges
  const std::vector<std::uint8_t> bytes = write_image(m);
  const ImageView v = view_of(bytes);
  CHECK(read_model_data(v) == m);
  CHECK(spec_violation(bytes) == "");
  CHECK(v.section(Section::kProductTargets).width == 2);
  CHECK(v.section(Section::kProductOffsets).width == 2);
  CHECK(v.section(Section::kStateRegion).width == 2);
  CHECK(v.section(Section::kStateBuchi).width == 1);
  CHECK(v.section(Section::kFtsTargets).width == 2);
  CHECK(v.section(Section::kFtsOffsets).width == 2);
  CHECK(v.section(Section::kRegionGlobal).width == 2);  // largest 60800
  CHECK(v.section(Section::kBorderTo).width == 4);      // 69999
  CHECK(v.section(Section::kStartAgent).width == 1);    // 255
}

TEST_CASE("a product at full capacity fits, with u32 offsets for 65536 edges") {
  const ModelData m =
      generated_model(static_cast<std::uint32_t>(kMaxProductStates),
                      static_cast<std::uint32_t>(kMaxProductEdges / kMaxProductStates));
  REQUIRE(m.edges.size() == kMaxProductEdges);
  const std::vector<std::uint8_t> bytes = write_image(m);
  const ImageView v = view_of(bytes);
  CHECK(read_model_data(v) == m);
  CHECK(v.section(Section::kProductOffsets).width == 4);
  CHECK(v.section(Section::kProductTargets).width == 2);
  CHECK(v.product_end(kMaxProductStates - 1) == kMaxProductEdges);

  const ImageStats stats = image_stats(v);
  std::uint64_t sum = stats.header_bytes + stats.padding_bytes;
  for (const SectionStats& s : stats.sections) sum += s.bytes;
  CHECK(sum == stats.total_bytes);
  CHECK(stats.total_bytes == bytes.size());
  const SectionStats& targets = stats.sections[index(Section::kProductTargets)];
  CHECK(targets.count == kMaxProductEdges);
  CHECK(targets.bytes == 2 * kMaxProductEdges);
  CHECK(targets.name == "product targets");
  CHECK(stats.padding_bytes < kSectionCount * kAlignment);
}

TEST_CASE("edges in any order are grouped by source, keeping their order per source") {
  ModelData m = small_model();
  const ModelData sorted = m;
  std::vector<ProductEdgeData> shuffled;
  for (std::size_t i = m.edges.size(); i-- > 0;) shuffled.push_back(m.edges[i]);
  m.edges = shuffled;  // reversed: per-source order reversed too
  std::swap(m.fts_edges.front(), m.fts_edges.back());
  std::swap(m.buchi_edges.front(), m.buchi_edges.back());
  const ModelData back = read_model_data(view_of(write_image(m)));
  // Sources come out ascending; within a source the input order is kept.
  std::vector<std::uint32_t> sources;
  for (const ProductEdgeData& e : back.edges) sources.push_back(e.from);
  CHECK(sources == std::vector<std::uint32_t>{0, 0, 1, 1, 1, 2, 3, 3, 4});
  CHECK(back.edges[2] == sorted.edges[4]);
  CHECK(back.edges[3] == sorted.edges[3]);
  CHECK(back.edges[4] == sorted.edges[2]);
  CHECK(back.fts_edges == std::vector<FtsEdgeData>{{0, 1, 1.0f},
                                                   {0, 0, 0.0f},
                                                   {1, 0, 1.0f},
                                                   {1, 1, 0.0f},
                                                   {1, 2, 1.25f},
                                                   {2, 2, 0.0f},
                                                   {2, 1, 1.25f}});
  REQUIRE(back.buchi_edges.size() == 4);
  CHECK(back.buchi_edges[0] == sorted.buchi_edges[1]);
  CHECK(back.buchi_edges[1] == sorted.buchi_edges[0]);
  CHECK(back.buchi_edges[2] == sorted.buchi_edges[3]);
  CHECK(back.buchi_edges[3] == sorted.buchi_edges[2]);
  CHECK(back.states == sorted.states);
}

TEST_CASE("a table over its firmware capacity is refused, naming the limit and the size") {
  struct Row {
    const char* what;
    void (*grow)(ModelData&);
    const char* message;
  };
  const Row rows[] = {
      {"product states",
       [](ModelData& m) {
         while (m.states.size() <= kMaxProductStates) {
           m.states.push_back({0, 0});
           m.accepting.push_back(false);
         }
       },
       "group collectors: the product has 8193 states; the firmware holds at most 8192 "
       "(kMaxProductStates)"},
      {"product edges",
       [](ModelData& m) {
         m.edges.resize(kMaxProductEdges + 1, {0, 0, 0.0f, 0xFF});
       },
       "group collectors: the product has 65537 edges; the firmware holds at most 65536 "
       "(kMaxProductEdges)"},
      {"regions",
       [](ModelData& m) {
         m.regions.resize(kMaxRegions + 1, {"x", 0, 0.0f, 0.0f, 0});
         m.workspace_regions = 5000;
       },
       "group collectors: the partial workspace has 1025 regions; the firmware holds at most "
       "1024 (kMaxRegions)"},
      {"FTS edges with borders",
       [](ModelData& m) {
         m.border_edges.resize(kMaxFtsEdges - 6, {0, 13, 1.0f});
       },
       "group collectors: the FTS has 8193 edges (self-loops and border edges included); the "
       "firmware holds at most 8192 (kMaxFtsEdges)"},
      {"NBA states",
       [](ModelData& m) {
         m.buchi_states = kMaxBuchiStates + 1;
         m.buchi_accepting.resize(kMaxBuchiStates + 1, false);
       },
       "group collectors: the NBA has 65 states; the firmware holds at most 64 "
       "(kMaxBuchiStates)"},
      {"NBA edges",
       [](ModelData& m) {
         m.buchi_edges.resize(kMaxBuchiEdges + 1, {0, 0, {}});
       },
       "group collectors: the NBA has 1025 edges; the firmware holds at most 1024 "
       "(kMaxBuchiEdges)"},
      {"cubes",
       [](ModelData& m) {
         m.buchi_edges[0].guard.resize(kMaxCubes, Cube{kT, 0});
       },
       "group collectors: the NBA has 4100 guard cubes; the firmware holds at most 4096 "
       "(kMaxCubes)"},
      {"requirements", [](ModelData& m) { m.requirements.resize(kMaxRequirements + 1, kO); },
       "group collectors: the product has 65 distinct couple-edge requirements; the firmware "
       "holds at most 64 (kMaxRequirements)"},
      {"propositions",
       [](ModelData& m) {
         m.props.resize(65, "p");
         m.prop_global.resize(65, 0);
       },
       "group collectors: the task has 65 propositions; the firmware holds at most 64 "
       "(kMaxPropositions)"},
      {"agents",
       [](ModelData& m) {
         m.starts.resize(kMaxAgents + 1, {"c", 0, 0});
       },
       "group collectors: the group has 257 agents; the firmware holds at most 256 "
       "(kMaxAgents)"},
      {"agent index", [](ModelData& m) { m.starts[1].agent_index = 300; },
       "group collectors: agent c2 has index 300 in the deployment; the firmware holds at most "
       "256 agents (kMaxAgents)"},
      {"group index", [](ModelData& m) { m.group_index = kMaxScenarioGroups; },
       "group collectors has index 64; a scenario holds at most 64 groups (kMaxScenarioGroups)"},
      {"workspace regions", [](ModelData& m) { m.workspace_regions = kMaxWorkspaceRegions + 1; },
       "group collectors: the workspace has 1048577 regions; the firmware holds at most 1048576 "
       "(kMaxWorkspaceRegions)"},
      {"workspace derived from a global id",
       [](ModelData& m) {
         m.workspace_regions = 0;
         m.regions[0].global_id = kMaxWorkspaceRegions;
       },
       "group collectors: the workspace has 1048577 regions; the firmware holds at most 1048576 "
       "(kMaxWorkspaceRegions)"},
  };
  for (const Row& row : rows) {
    SUBCASE(row.what) {
      ModelData m = small_model();
      row.grow(m);
      CHECK(user_error_of(m) == row.message);
    }
  }
}

TEST_CASE("one state over the product capacity is refused where the full one fits") {
  ModelData m = generated_model(static_cast<std::uint32_t>(kMaxProductStates), 1);
  CHECK_NOTHROW((void)write_image(m));
  m.states.push_back({0, 0});
  m.accepting.push_back(false);
  CHECK(user_error_of(m) ==
        "group generated: the product has 8193 states; the firmware holds at most 8192 "
        "(kMaxProductStates)");
}

TEST_CASE("a name with a NUL byte is a user error; an inconsistent model is a bug") {
  ModelData m = small_model();
  m.regions[1].name = std::string("do\0or", 5);
  CHECK(user_error_of(m) ==
        "group collectors: region 'do\\0or' contains a NUL character, which a model image "
        "cannot hold");

  ModelData bad = small_model();
  bad.edges[3].to = 5;  // past the 5 states
  CHECK_THROWS_AS((void)write_image(bad), std::invalid_argument);
  bad = small_model();
  bad.edges[0].requirement = 2;  // only 2 requirements
  CHECK_THROWS_AS((void)write_image(bad), std::invalid_argument);
  bad = small_model();
  bad.accepting[3] = false;  // disagrees with NBA state 1
  CHECK_THROWS_AS((void)write_image(bad), std::invalid_argument);
  bad = small_model();
  bad.fts_edges[1].weight = -1.0f;
  CHECK_THROWS_AS((void)write_image(bad), std::invalid_argument);
}

TEST_CASE("an unset workspace size is taken from the largest global id") {
  ModelData m = small_model();
  m.workspace_regions = 0;
  CHECK(view_of(write_image(m)).workspace_regions() == 14);  // border edge to region 13
}

TEST_CASE("load_product fills the planner graph with the image's product") {
  const std::vector<std::uint8_t> bytes = write_image(small_model());
  const ImageView v = view_of(bytes);
  auto graph = std::make_unique<planner::StaticGraph<16, 32>>();
  std::vector<planner::EdgeInput> scratch(32);
  REQUIRE(load_product(v, scratch, *graph) == Status::kOk);
  const planner::GraphView g = graph->view();
  REQUIRE(g.state_count == v.product_state_count());
  REQUIRE(g.edge_count() == v.product_edge_count());
  for (std::uint32_t s = 0; s <= g.state_count; ++s) CHECK(g.offsets[s] == v.product_begin(s));
  for (std::uint32_t e = 0; e < g.edge_count(); ++e) {
    CHECK(g.targets[e] == v.product_target(e));
    CHECK(g.weights[e] == v.product_weight(e));
    CHECK(g.requirement[e] == v.product_requirement(e));
  }
  // The couple-edges out of the door state (1) carry τ = {o, o2}.
  int couple_edges = 0;
  for (std::uint32_t e = g.begin(1); e < g.end(1); ++e)
    if (g.requirement[e] == 0) ++couple_edges;
  CHECK(couple_edges == 2);

  std::vector<planner::EdgeInput> small_scratch(8);
  CHECK(load_product(v, small_scratch, *graph) == Status::kCapacityExceeded);
  auto tiny = std::make_unique<planner::StaticGraph<4, 32>>();
  CHECK(load_product(v, scratch, *tiny) == Status::kCapacityExceeded);
}

TEST_CASE("declared_size lets a reader slice an image out of a larger buffer") {
  std::vector<std::uint8_t> bytes = write_image(small_model());
  const std::size_t size = bytes.size();
  bytes.resize(size + 100, 0xAB);  // a flash partition's tail
  const Result<std::uint32_t> declared = ImageView::declared_size(bytes);
  REQUIRE(declared.ok());
  CHECK(*declared == size);
  CHECK(ImageView::from_bytes(bytes).status() == Status::kCorrupt);
  CHECK(ImageView::from_bytes(std::span(bytes).first(*declared)).ok());
  const std::vector<std::uint8_t> junk = {'n', 'o', 't', ' ', 'a', 'n', ' ', 'i', 'm', 'g'};
  CHECK(ImageView::declared_size(junk).status() == Status::kBadMagic);
}

TEST_CASE("a model with no regions, no product and no agents round-trips") {
  ModelData m;
  m.group = "";
  m.task = "true";
  m.buchi_states = 1;
  m.buchi_accepting = {true};
  m.buchi_edges = {{0, 0, {Cube{}}}};
  const std::vector<std::uint8_t> bytes = write_image(m);
  CHECK(spec_violation(bytes) == "");
  const ImageView v = view_of(bytes);
  CHECK(read_model_data(v) == m);
  CHECK(v.group_name().empty());
  CHECK(v.section(Section::kProductOffsets).count() == 1);
  CHECK(v.section(Section::kAccepting).length == 0);
  CHECK(v.section(Section::kRegionXy).length == 0);
}
