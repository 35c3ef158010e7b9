// Hand-made models for the image tests: a small coupled-door group whose image every corruption
// test walks byte by byte, and generated ones that force wider integer fields.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "host/image/model_data.h"
#include "shared/image/format.h"
#include "shared/image/reader.h"

namespace couplet::image::testing {

// Propositions: d (door, local), o and o2 (switches, remote), t (target, local).
inline constexpr PropSet kD = 1u << 0, kO = 1u << 1, kO2 = 1u << 2, kT = 1u << 3;

// A collector that must cross a door held open by two remote switches (docs/design.md §3.6):
// every edge leaving the door region is a couple-edge with τ = {o, o2}.
inline ModelData small_model() {
  ModelData m;
  m.group = "collectors";
  m.group_index = 1;
  m.speed = 0.5f;
  m.importance = -2;
  m.task = "G(d -> (o & o2)) & GF t";
  m.props = {"d", "o", "o2", "t"};
  m.prop_global = {5, 2, 3, 7};
  m.remote = kO | kO2;
  m.workspace_regions = 20;
  m.regions = {
      {"hall", 10, 0.0f, 0.0f, 0}, {"door", 11, 1.0f, 0.0f, kD}, {"room", 12, 2.0f, 0.5f, kT}};
  // Grouped by source, self-loops (weight 0: waiting costs no distance) included.
  m.fts_edges = {{0, 0, 0.0f},  {0, 1, 1.0f},  {1, 0, 1.0f}, {1, 1, 0.0f},
                 {1, 2, 1.25f}, {2, 1, 1.25f}, {2, 2, 0.0f}};
  m.border_edges = {{0, 13, 1.5f}};
  m.buchi_states = 2;
  m.buchi_initial = 0;
  m.buchi_accepting = {false, true};
  m.buchi_edges = {{0, 0, {{0, kD | kT}, {kO | kO2, kT}}},
                   {0, 1, {{kT, kD}}},
                   {1, 0, {{0, kD | kT}, {kO | kO2, kT}}},
                   {1, 1, {{kT, 0}}}};
  m.states = {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {1, 1}};
  m.accepting = {false, false, false, true, true};
  m.requirements = {kO | kO2, kO};
  m.edges = {{0, 0, 0.0f, 0xFF}, {0, 1, 1.0f, 0xFF},  {1, 0, 1.0f, 0},
             {1, 1, 0.0f, 1},    {1, 2, 1.25f, 0},    {2, 3, 0.0f, 0xFF},
             {3, 3, 0.0f, 0xFF}, {3, 4, 1.25f, 0xFF}, {4, 0, 1.0f, 0}};
  m.starts = {{"c1", 3, 0}, {"c2", 4, 0}};
  return m;
}

// `states` product states over 300 regions, `per_state` edges each: >255 of everything forces
// u16 indices, ≥ 65536 edges forces u32 offsets.
inline ModelData generated_model(std::uint32_t states, std::uint32_t per_state) {
  ModelData m;
  m.group = "generated";
  m.task = "GF p";
  m.props = {"p", "q"};
  m.prop_global = {0, 1};
  m.remote = 0b10;
  m.workspace_regions = 70000;
  const std::uint32_t regions = 300;
  for (std::uint32_t r = 0; r < regions; ++r) {
    std::string name = "r";  // not "r" + ...: GCC 12 warns falsely (-Wrestrict) on that
    name += std::to_string(r);
    m.regions.push_back(
        {name, 1000 + 200 * r, static_cast<float>(r), 0.0f, r % 7 == 0 ? PropSet{1} : PropSet{0}});
    m.fts_edges.push_back({r, r, 0.0f});
    m.fts_edges.push_back({r, (r + 1) % regions, 1.0f});
  }
  m.border_edges = {{0, 69999, 2.0f}, {299, 5, 2.0f}};
  m.buchi_states = 2;
  m.buchi_accepting = {false, true};
  m.buchi_edges = {{0, 0, {{0, 1}}}, {0, 1, {{1, 0}, {2, 0}}}, {1, 0, {{0, 0}}}};
  m.requirements = {0b10};
  for (std::uint32_t s = 0; s < states; ++s) {
    const std::uint32_t q = s < states / 2 ? 0 : 1;
    m.states.push_back({s % regions, q});
    m.accepting.push_back(q == 1);
    for (std::uint32_t k = 0; k < per_state; ++k)
      m.edges.push_back({s, (s * 7 + k * 131 + 1) % states, 0.5f * static_cast<float>(k),
                         static_cast<std::uint8_t>(k == 3 ? 0 : 0xFF)});
  }
  m.starts = {{"a", 0, 0}, {"b", 1, states - 1}, {"c", 255, states / 2}};
  return m;
}

// Little-endian patching of a valid image, then the CRC recomputed so that only the structural
// validator can object.
inline void put_le(std::vector<std::uint8_t>& bytes, std::size_t at, std::uint64_t value,
                   std::size_t width) {
  for (std::size_t i = 0; i < width; ++i)
    bytes.at(at + i) = static_cast<std::uint8_t>(value >> (8 * i));
}
inline std::uint64_t get_le(const std::vector<std::uint8_t>& bytes, std::size_t at,
                            std::size_t width) {
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < width; ++i) v |= std::uint64_t{bytes.at(at + i)} << (8 * i);
  return v;
}
inline void fix_crc(std::vector<std::uint8_t>& bytes) {
  put_le(bytes, kCrcOffset, image_checksum(bytes), 4);
}
// Sets element i of section s (its width read from the section table) and fixes the CRC.
inline void patch_element(std::vector<std::uint8_t>& bytes, Section s, std::size_t i,
                          std::uint64_t value) {
  const std::size_t entry = kSectionTableOffset + index(s) * kSectionEntrySize;
  const std::size_t offset = get_le(bytes, entry, 4);
  const std::size_t width = bytes.at(entry + 8);
  put_le(bytes, offset + i * width, value, width);
  fix_crc(bytes);
}
inline std::uint64_t element(const std::vector<std::uint8_t>& bytes, Section s, std::size_t i) {
  const std::size_t entry = kSectionTableOffset + index(s) * kSectionEntrySize;
  return get_le(bytes, get_le(bytes, entry, 4) + i * bytes.at(entry + 8), bytes.at(entry + 8));
}

}  // namespace couplet::image::testing
