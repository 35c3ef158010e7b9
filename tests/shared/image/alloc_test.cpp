// The reader is firmware code: validating an image, reading every field and loading the product
// into the planner graph must not touch the heap. Counted with the replaced global operator new of
// tests/support/counting_new.h.
#include <doctest/doctest.h>

#include "tests/support/counting_new.h"

#include <cstdlib>
#include <memory>
#include <new>
#include <vector>

#include "host/image/image_writer.h"
#include "sample_models.h"
#include "shared/image/reader.h"
#include "shared/planner/graph.h"

using couplet::testing::g_allocations;

using namespace couplet;
using namespace couplet::image;

TEST_CASE("validating, reading and loading an image allocates nothing") {
  const std::vector<std::uint8_t> bytes = write_image(image::testing::generated_model(600, 4));
  auto graph = std::make_unique<planner::StaticGraph<1024, 4096>>();
  std::vector<planner::EdgeInput> scratch(4096);

  const std::size_t before_probe = g_allocations;
  { auto probe = std::make_unique<int>(1); }
  REQUIRE(g_allocations == before_probe + 1);  // the hook sees allocations

  const std::size_t before = g_allocations;
  const Result<ImageView> view = ImageView::from_bytes(bytes);
  REQUIRE(view.ok());
  std::uint64_t sum = 0;
  for (std::uint32_t r = 0; r < view->region_count(); ++r) {
    sum += view->region_name(r).size() + view->region_global(r) + view->region_labels(r);
    for (std::uint32_t e = view->fts_begin(r); e < view->fts_end(r); ++e)
      sum += view->fts_target(e);
  }
  for (std::uint32_t q = 0; q < view->buchi_state_count(); ++q)
    for (std::uint32_t e = view->buchi_begin(q); e < view->buchi_end(q); ++e)
      for (std::uint32_t c = view->guard_begin(e); c < view->guard_end(e); ++c)
        sum += view->cube(c).pos;
  for (std::uint32_t s = 0; s < view->product_state_count(); ++s)
    sum += view->state_region(s) + (view->accepting(s) ? 1 : 0);
  for (std::uint32_t i = 0; i < view->start_count(); ++i)
    sum += view->start_state(i) + view->start_agent_name(i).size();
  const Status loaded = load_product(*view, scratch, *graph);
  const std::size_t after = g_allocations;

  CHECK(loaded == Status::kOk);
  CHECK(graph->view().edge_count() == 2400);
  CHECK(sum > 0);
  CHECK(after == before);
}
