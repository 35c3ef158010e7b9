// Everything one group's model image holds, in plain host types: the host fills it from the
// scenario, the NBA and the product (Algorithm 1), and image_writer turns it into bytes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "shared/logic/guard.h"

namespace couplet::image {

struct RegionData {
  std::string name;             // region id in the scenario
  std::uint32_t global_id = 0;  // index in the scenario's workspace
  float x = 0.0f;               // metres
  float y = 0.0f;
  PropSet labels = 0;  // over ModelData::props (local bits)

  bool operator==(const RegionData&) const = default;
};

struct FtsEdgeData {       // within the partial workspace; self-loops included
  std::uint32_t from = 0;  // local region index
  std::uint32_t to = 0;
  float weight = 0.0f;

  bool operator==(const FtsEdgeData&) const = default;
};

struct BorderEdgeData {  // from a local region to a workspace region outside the partial workspace
  std::uint32_t from = 0;       // local region index
  std::uint32_t to_global = 0;  // global region id
  float weight = 0.0f;

  bool operator==(const BorderEdgeData&) const = default;
};

struct BuchiEdgeData {
  std::uint32_t from = 0;
  std::uint32_t to = 0;
  std::vector<Cube> guard;  // disjunction over ModelData::props

  bool operator==(const BuchiEdgeData&) const = default;
};

struct ProductStateData {
  std::uint32_t region = 0;  // local region index
  std::uint32_t buchi = 0;   // NBA state

  bool operator==(const ProductStateData&) const = default;
};

struct ProductEdgeData {
  std::uint32_t from = 0;
  std::uint32_t to = 0;
  float weight = 0.0f;
  std::uint8_t requirement = 0xFF;  // index into requirements, 0xFF = ordinary edge

  bool operator==(const ProductEdgeData&) const = default;
};

struct StartData {
  std::string agent;
  std::uint32_t agent_index = 0;  // index in the deployment's agent table
  std::uint32_t state = 0;        // product state

  bool operator==(const StartData&) const = default;
};

struct ModelData {
  std::string group;
  std::uint32_t group_index = 0;
  float speed = 1.0f;  // m/s
  std::int32_t importance = 0;
  std::string task;  // LTL text as written (for --info and traces)

  std::vector<std::string> props;         // local proposition names; bit i = props[i]
  std::vector<std::uint8_t> prop_global;  // global proposition id of each local one
  PropSet remote = 0;                     // local bits that are remote propositions

  // Regions of the whole workspace: every global region id is below it. 0 lets the image writer
  // take 1 + the largest global id the model mentions.
  std::uint32_t workspace_regions = 0;
  std::vector<RegionData> regions;
  std::vector<FtsEdgeData> fts_edges;
  std::vector<BorderEdgeData> border_edges;

  std::uint32_t buchi_states = 0;
  std::uint32_t buchi_initial = 0;
  std::vector<bool> buchi_accepting;
  std::vector<BuchiEdgeData> buchi_edges;

  std::vector<ProductStateData> states;
  std::vector<bool> accepting;  // per product state
  std::vector<ProductEdgeData> edges;
  std::vector<PropSet> requirements;  // τ sets of couple-edges

  std::vector<StartData> starts;

  bool operator==(const ModelData&) const = default;
};

}  // namespace couplet::image
