#include "host/image/image_writer.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include "host/util/error.h"
#include "shared/core/capacity.h"
#include "shared/core/csr.h"
#include "shared/core/region_id.h"

namespace couplet::image {
namespace {

// One section's elements before they are given a width (floats as their bit patterns).
struct Column {
  std::vector<std::uint64_t> values;
  std::uint8_t width = 1;
};

// A name for a message: a NUL would cut the message short, so it shows as \0.
std::string printable(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '\0')
      out += "\\0";
    else
      out += c;
  }
  return out;
}

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("model image: " + what);
}

void check_capacity(const ModelData& m, std::string_view table, std::size_t size,
                    std::string_view unit, std::size_t limit, std::string_view limit_name) {
  if (size <= limit) return;
  throw UserError("group " + printable(m.group) + ": " + std::string(table) + " has " +
                  std::to_string(size) + " " + std::string(unit) + "; the firmware holds at most " +
                  std::to_string(limit) + " (" + std::string(limit_name) + ")");
}

void check_capacities(const ModelData& m) {
  std::size_t cubes = 0;
  for (const BuchiEdgeData& e : m.buchi_edges) cubes += e.guard.size();
  check_capacity(m, "the task", m.props.size(), "propositions",
                 static_cast<std::size_t>(kMaxPropositions), "kMaxPropositions");
  check_capacity(m, "the partial workspace", m.regions.size(), "regions", kMaxRegions,
                 "kMaxRegions");
  check_capacity(m, "the FTS", m.fts_edges.size() + m.border_edges.size(),
                 "edges (self-loops and border edges included)", kMaxFtsEdges, "kMaxFtsEdges");
  check_capacity(m, "the NBA", m.buchi_states, "states", kMaxBuchiStates, "kMaxBuchiStates");
  check_capacity(m, "the NBA", m.buchi_edges.size(), "edges", kMaxBuchiEdges, "kMaxBuchiEdges");
  check_capacity(m, "the NBA", cubes, "guard cubes", kMaxCubes, "kMaxCubes");
  check_capacity(m, "the product", m.states.size(), "states", kMaxProductStates,
                 "kMaxProductStates");
  check_capacity(m, "the product", m.edges.size(), "edges", kMaxProductEdges, "kMaxProductEdges");
  check_capacity(m, "the product", m.requirements.size(), "distinct couple-edge requirements",
                 kMaxRequirements, "kMaxRequirements");
  check_capacity(m, "the group", m.starts.size(), "agents", kMaxAgents, "kMaxAgents");
  if (m.group_index >= kMaxScenarioGroups)
    throw UserError("group " + printable(m.group) + " has index " + std::to_string(m.group_index) +
                    "; a scenario holds at most " + std::to_string(kMaxScenarioGroups) +
                    " groups (kMaxScenarioGroups)");
  for (const StartData& s : m.starts)
    if (s.agent_index >= kMaxAgents)
      throw UserError("group " + printable(m.group) + ": agent " + printable(s.agent) +
                      " has index " + std::to_string(s.agent_index) +
                      " in the deployment; the firmware holds at most " +
                      std::to_string(kMaxAgents) + " agents (kMaxAgents)");
}

bool valid_weight(float w) {
  return std::isfinite(w) && w >= 0.0f;
}

PropSet prop_mask(std::size_t props) {
  return props >= 64 ? ~PropSet{0} : (PropSet{1} << props) - 1;
}

// Everything the validator would reject, reported with what is wrong.
void check_consistency(const ModelData& m, std::uint32_t workspace_regions) {
  const std::size_t regions = m.regions.size();
  const PropSet mask = prop_mask(m.props.size());
  require(std::isfinite(m.speed) && m.speed > 0.0f, "speed must be finite and positive");
  require(m.prop_global.size() == m.props.size(), "one global id per proposition");
  require((m.remote & ~mask) == 0, "remote mask names propositions the task does not have");
  PropSet seen = 0;
  for (std::uint8_t g : m.prop_global) {
    require(g < kMaxPropositions, "global proposition id " + std::to_string(g) + " is not below " +
                                      std::to_string(kMaxPropositions));
    require(((seen >> g) & 1u) == 0, "global proposition id " + std::to_string(g) + " twice");
    seen |= PropSet{1} << g;
  }
  for (std::size_t r = 0; r < regions; ++r) {
    const RegionData& d = m.regions[r];
    require(d.global_id < workspace_regions,
            "region " + d.name + " has global id " + std::to_string(d.global_id) +
                " of a workspace of " + std::to_string(workspace_regions));
    require((d.labels & ~mask) == 0, "region " + d.name + " has labels beyond the propositions");
    require((d.labels & m.remote) == 0, "region " + d.name + " is labelled with a remote one");
    require(std::isfinite(d.x) && std::isfinite(d.y), "region " + d.name + " position");
  }
  for (const FtsEdgeData& e : m.fts_edges)
    require(e.from < regions && e.to < regions && valid_weight(e.weight),
            "FTS edge " + std::to_string(e.from) + "->" + std::to_string(e.to));
  for (const BorderEdgeData& e : m.border_edges)
    require(e.from < regions && e.to_global < workspace_regions && valid_weight(e.weight),
            "border edge " + std::to_string(e.from) + "->" + std::to_string(e.to_global));
  require(m.buchi_states > 0 && m.buchi_initial < m.buchi_states, "NBA initial state");
  require(m.buchi_accepting.size() == m.buchi_states, "one accepting flag per NBA state");
  for (const BuchiEdgeData& e : m.buchi_edges) {
    require(e.from < m.buchi_states && e.to < m.buchi_states,
            "NBA edge " + std::to_string(e.from) + "->" + std::to_string(e.to));
    for (const Cube& c : e.guard)
      require(((c.pos | c.neg) & ~mask) == 0, "NBA guard beyond the propositions");
  }
  require(m.accepting.size() == m.states.size(), "one accepting flag per product state");
  for (std::size_t s = 0; s < m.states.size(); ++s) {
    const ProductStateData& d = m.states[s];
    require(d.region < regions && d.buchi < m.buchi_states,
            "product state " + std::to_string(s) + " out of range");
    require(m.accepting[s] == m.buchi_accepting[d.buchi],
            "product state " + std::to_string(s) + " accepting flag differs from its NBA state");
  }
  for (const ProductEdgeData& e : m.edges)
    require(e.from < m.states.size() && e.to < m.states.size() && valid_weight(e.weight) &&
                (e.requirement == planner::kNoRequirement || e.requirement < m.requirements.size()),
            "product edge " + std::to_string(e.from) + "->" + std::to_string(e.to));
  for (PropSet tau : m.requirements)
    require(tau != 0 && (tau & ~m.remote) == 0, "a requirement must be non-empty remote props");
  for (const StartData& s : m.starts)
    require(s.state < m.states.size(), "agent " + s.agent + " starts outside the product");
}

// The workspace size the header records: the model's, or one past its largest global id.
// UserError above kMaxWorkspaceRegions, which the reader refuses.
std::uint32_t derive_workspace_regions(const ModelData& m) {
  std::uint64_t n = m.workspace_regions;
  if (n == 0) {
    for (const RegionData& r : m.regions) n = std::max<std::uint64_t>(n, r.global_id + 1ull);
    for (const BorderEdgeData& e : m.border_edges)
      n = std::max<std::uint64_t>(n, e.to_global + 1ull);
  }
  check_capacity(m, "the workspace", static_cast<std::size_t>(n), "regions", kMaxWorkspaceRegions,
                 "kMaxWorkspaceRegions");
  return static_cast<std::uint32_t>(n);
}

std::uint64_t float_bits(float f) {
  return std::bit_cast<std::uint32_t>(f);
}

void append_bits(Column& col, const std::vector<bool>& bits) {
  col.values.assign((bits.size() + 7) / 8, 0);
  for (std::size_t i = 0; i < bits.size(); ++i)
    if (bits[i]) col.values[i / 8] |= 1u << (i % 8);
}

// Stable grouping by source: offsets (nodes + 1) and the input index of each CSR slot.
template <class Edge, class From>
std::pair<std::vector<std::uint64_t>, std::vector<std::size_t>> csr_order(
    std::size_t nodes, const std::vector<Edge>& edges, From from) {
  std::vector<std::uint64_t> offsets(nodes + 1, 0);
  std::vector<std::size_t> order(edges.size());
  scatter_csr(
      nodes, offsets.data(),
      [&](const auto& f) {
        for (std::size_t i = 0; i < edges.size(); ++i) f(from(edges[i]), i);
      },
      [&](std::uint64_t slot, std::size_t i) { order[slot] = i; });
  return {offsets, order};
}

void put16(std::vector<std::uint8_t>& out, std::size_t at, std::uint16_t v) {
  out[at] = static_cast<std::uint8_t>(v);
  out[at + 1] = static_cast<std::uint8_t>(v >> 8);
}
void put(std::vector<std::uint8_t>& out, std::size_t at, std::uint64_t v, std::size_t width) {
  for (std::size_t i = 0; i < width; ++i) out[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
}
void put32(std::vector<std::uint8_t>& out, std::size_t at, std::uint32_t v) {
  put(out, at, v, 4);
}

std::size_t align(std::size_t n) {
  return (n + kAlignment - 1) / kAlignment * kAlignment;
}

}  // namespace

std::vector<std::uint8_t> write_image(const ModelData& m) {
  check_capacities(m);
  const std::uint32_t workspace_regions = derive_workspace_regions(m);
  check_consistency(m, workspace_regions);

  std::array<Column, kSectionCount> cols;
  auto col = [&](Section s) -> std::vector<std::uint64_t>& { return cols[index(s)].values; };

  // Strings: group, task, propositions, regions, agents (format.h).
  std::string blob;
  auto& string_offsets = col(Section::kStringOffsets);
  auto add_string = [&](const std::string& s, const std::string& what) {
    if (s.find('\0') != std::string::npos)
      throw UserError("group " + printable(m.group) + ": " + what +
                      " contains a NUL character, which a model image cannot hold");
    string_offsets.push_back(blob.size());
    blob += s;
    blob += '\0';
  };
  add_string(m.group, "the group name");
  add_string(m.task, "the task");
  for (const std::string& p : m.props) add_string(p, "proposition '" + printable(p) + "'");
  for (const RegionData& r : m.regions) add_string(r.name, "region '" + printable(r.name) + "'");
  for (const StartData& s : m.starts) add_string(s.agent, "agent '" + printable(s.agent) + "'");
  string_offsets.push_back(blob.size());
  for (char c : blob) col(Section::kStringBytes).push_back(static_cast<unsigned char>(c));

  for (std::uint8_t g : m.prop_global) col(Section::kPropGlobal).push_back(g);
  for (const RegionData& r : m.regions) {
    col(Section::kRegionGlobal).push_back(r.global_id);
    col(Section::kRegionXy).push_back(float_bits(r.x));
    col(Section::kRegionXy).push_back(float_bits(r.y));
    col(Section::kRegionLabels).push_back(r.labels);
  }

  auto [fts_offsets, fts_order] =
      csr_order(m.regions.size(), m.fts_edges, [](const FtsEdgeData& e) { return e.from; });
  col(Section::kFtsOffsets) = fts_offsets;
  for (std::size_t i : fts_order) {
    col(Section::kFtsTargets).push_back(m.fts_edges[i].to);
    col(Section::kFtsWeights).push_back(float_bits(m.fts_edges[i].weight));
  }
  for (const BorderEdgeData& e : m.border_edges) {
    col(Section::kBorderFrom).push_back(e.from);
    col(Section::kBorderTo).push_back(e.to_global);
    col(Section::kBorderWeights).push_back(float_bits(e.weight));
  }

  append_bits(cols[index(Section::kBuchiAccepting)], m.buchi_accepting);
  auto [buchi_offsets, buchi_order] =
      csr_order(m.buchi_states, m.buchi_edges, [](const BuchiEdgeData& e) { return e.from; });
  col(Section::kBuchiOffsets) = buchi_offsets;
  std::uint64_t cubes = 0;
  for (std::size_t i : buchi_order) {
    const BuchiEdgeData& e = m.buchi_edges[i];
    col(Section::kBuchiTargets).push_back(e.to);
    col(Section::kBuchiCubeOffsets).push_back(cubes);
    for (const Cube& c : e.guard) {
      col(Section::kCubes).push_back(c.pos);
      col(Section::kCubes).push_back(c.neg);
    }
    cubes += e.guard.size();
  }
  col(Section::kBuchiCubeOffsets).push_back(cubes);

  for (const ProductStateData& s : m.states) {
    col(Section::kStateRegion).push_back(s.region);
    col(Section::kStateBuchi).push_back(s.buchi);
  }
  append_bits(cols[index(Section::kAccepting)], m.accepting);
  auto [product_offsets, product_order] =
      csr_order(m.states.size(), m.edges, [](const ProductEdgeData& e) { return e.from; });
  col(Section::kProductOffsets) = product_offsets;
  for (std::size_t i : product_order) {
    col(Section::kProductTargets).push_back(m.edges[i].to);
    col(Section::kProductWeights).push_back(float_bits(m.edges[i].weight));
    col(Section::kProductRequirements).push_back(m.edges[i].requirement);
  }
  for (PropSet tau : m.requirements) col(Section::kRequirements).push_back(tau);
  for (const StartData& s : m.starts) {
    col(Section::kStartAgent).push_back(s.agent_index);
    col(Section::kStartState).push_back(s.state);
  }

  std::array<std::uint32_t, kCountCount> counts{};
  auto set = [&](Count c, std::size_t n) { counts[index(c)] = static_cast<std::uint32_t>(n); };
  set(Count::kProps, m.props.size());
  set(Count::kRegions, m.regions.size());
  set(Count::kFtsEdges, m.fts_edges.size());
  set(Count::kBorderEdges, m.border_edges.size());
  set(Count::kBuchiStates, m.buchi_states);
  set(Count::kBuchiEdges, m.buchi_edges.size());
  set(Count::kCubes, cubes);
  set(Count::kProductStates, m.states.size());
  set(Count::kProductEdges, m.edges.size());
  set(Count::kRequirements, m.requirements.size());
  set(Count::kStarts, m.starts.size());
  set(Count::kStrings, string_offsets.size() - 1);
  if (blob.size() > std::numeric_limits<std::uint32_t>::max())
    throw UserError("group " + printable(m.group) + ": the model's names and task take " +
                    std::to_string(blob.size()) + " bytes; the format holds at most 4 GiB");
  set(Count::kStringBytes, blob.size());

  // Place the sections.
  std::array<std::size_t, kSectionCount> offsets{};
  std::size_t cursor = kDataOffset;
  for (std::size_t i = 0; i < kSectionCount; ++i) {
    Column& c = cols[i];
    switch (kSectionSpecs[i].kind) {
      case Kind::kUnsigned: {
        const auto it = std::max_element(c.values.begin(), c.values.end());
        c.width = narrowest_width(it == c.values.end() ? 0 : *it);
        break;
      }
      case Kind::kFloat32:
        c.width = 4;
        break;
      case Kind::kU64:
        c.width = 8;
        break;
      case Kind::kBytes:
      case Kind::kBits:
        c.width = 1;
        break;
    }
    if (c.values.size() != expected_count(static_cast<Section>(i), counts))
      throw std::logic_error("model image: section " + std::string(kSectionSpecs[i].name) +
                             " has the wrong element count");
    offsets[i] = align(cursor);
    cursor = offsets[i] + c.values.size() * c.width;
  }
  const std::size_t total = align(cursor);
  if (total > std::numeric_limits<std::uint32_t>::max())
    throw UserError("group " + printable(m.group) + ": the model image would take " +
                    std::to_string(total) + " bytes; the format holds at most 4 GiB");

  std::vector<std::uint8_t> out(total, 0);
  std::copy(kMagic.begin(), kMagic.end(), out.begin());
  put16(out, kVersionOffset, kFormatVersion);
  put16(out, kFlagsOffset, 0);
  put32(out, kTotalSizeOffset, static_cast<std::uint32_t>(total));
  put16(out, kSectionCountOffset, static_cast<std::uint16_t>(kSectionCount));
  put32(out, kGroupIndexOffset, m.group_index);
  put32(out, kSpeedOffset, std::bit_cast<std::uint32_t>(m.speed));
  put32(out, kImportanceOffset, static_cast<std::uint32_t>(m.importance));
  put32(out, kBuchiInitialOffset, m.buchi_initial);
  put(out, kRemoteOffset, m.remote, 8);
  put32(out, kWorkspaceRegionsOffset, workspace_regions);
  for (std::size_t i = 0; i < kCountCount; ++i) put32(out, kCountsOffset + 4 * i, counts[i]);
  for (std::size_t i = 0; i < kSectionCount; ++i) {
    const Column& c = cols[i];
    const std::size_t entry = kSectionTableOffset + i * kSectionEntrySize;
    put32(out, entry, static_cast<std::uint32_t>(offsets[i]));
    put32(out, entry + 4, static_cast<std::uint32_t>(c.values.size() * c.width));
    out[entry + 8] = c.width;
    out[entry + 9] = static_cast<std::uint8_t>(i);
    for (std::size_t k = 0; k < c.values.size(); ++k)
      put(out, offsets[i] + k * c.width, c.values[k], c.width);
  }
  put32(out, kCrcOffset, image_checksum(out));

  // The writer and the validator must agree; a disagreement is a bug in one of them.
  const Result<ImageView> view = ImageView::from_bytes(out);
  if (!view.ok())
    throw std::logic_error(std::string("model image: the written image does not validate: ") +
                           to_string(view.status()));
  return out;
}

ImageStats image_stats(const ImageView& image) {
  ImageStats stats;
  stats.header_bytes =
      static_cast<std::uint32_t>(kSectionTableOffset + kSectionCount * kSectionEntrySize);
  std::uint32_t used = stats.header_bytes;
  for (std::size_t i = 0; i < kSectionCount; ++i) {
    const SectionInfo s = image.section(static_cast<Section>(i));
    stats.sections[i] = {kSectionSpecs[i].name, s.count(), s.width, s.length};
    used += s.length;
  }
  stats.total_bytes = image.size_bytes();
  stats.padding_bytes = stats.total_bytes - used;
  return stats;
}

ModelData read_model_data(const ImageView& v) {
  ModelData m;
  m.group = std::string(v.group_name());
  m.group_index = v.group_index();
  m.speed = v.speed();
  m.importance = v.importance();
  m.task = std::string(v.task());
  for (std::uint32_t i = 0; i < v.prop_count(); ++i) {
    m.props.emplace_back(v.prop_name(i));
    m.prop_global.push_back(v.prop_global(i));
  }
  m.remote = v.remote();
  m.workspace_regions = v.workspace_regions();
  for (std::uint32_t r = 0; r < v.region_count(); ++r) {
    m.regions.push_back({std::string(v.region_name(r)), v.region_global(r), v.region_x(r),
                         v.region_y(r), v.region_labels(r)});
    for (std::uint32_t e = v.fts_begin(r); e < v.fts_end(r); ++e)
      m.fts_edges.push_back({r, v.fts_target(e), v.fts_weight(e)});
  }
  for (std::uint32_t i = 0; i < v.border_edge_count(); ++i)
    m.border_edges.push_back({v.border_from(i), v.border_to_global(i), v.border_weight(i)});

  m.buchi_states = v.buchi_state_count();
  m.buchi_initial = v.buchi_initial();
  for (std::uint32_t q = 0; q < m.buchi_states; ++q) {
    m.buchi_accepting.push_back(v.buchi_accepting(q));
    for (std::uint32_t e = v.buchi_begin(q); e < v.buchi_end(q); ++e) {
      BuchiEdgeData edge{q, v.buchi_target(e), {}};
      for (std::uint32_t c = v.guard_begin(e); c < v.guard_end(e); ++c)
        edge.guard.push_back(v.cube(c));
      m.buchi_edges.push_back(std::move(edge));
    }
  }

  for (std::uint32_t s = 0; s < v.product_state_count(); ++s) {
    m.states.push_back({v.state_region(s), v.state_buchi(s)});
    m.accepting.push_back(v.accepting(s));
    for (std::uint32_t e = v.product_begin(s); e < v.product_end(s); ++e)
      m.edges.push_back({s, v.product_target(e), v.product_weight(e), v.product_requirement(e)});
  }
  for (std::uint32_t i = 0; i < v.requirement_count(); ++i)
    m.requirements.push_back(v.requirement(i));
  for (std::uint32_t i = 0; i < v.start_count(); ++i)
    m.starts.push_back(
        {std::string(v.start_agent_name(i)), v.start_agent_index(i), v.start_state(i)});
  return m;
}

}  // namespace couplet::image
