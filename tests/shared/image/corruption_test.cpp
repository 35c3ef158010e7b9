// The validator against damaged images: every byte flip and truncation of a small image, flips
// with a recomputed CRC (so the structural checks alone decide), boundary values in every header
// and table field, and the status each kind of damage yields. Each candidate is validated from
// an exactly-sized copy, so AddressSanitizer sees any read past the image.
#include <doctest/doctest.h>

#include <bit>
#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "host/image/image_writer.h"
#include "sample_models.h"
#include "shared/core/capacity.h"
#include "shared/core/region_id.h"
#include "shared/image/reader.h"
#include "spec_checker.h"

using namespace couplet;
using namespace couplet::image;
using namespace couplet::image::testing;

namespace {

const std::vector<std::uint8_t>& small_image() {
  static const std::vector<std::uint8_t> bytes = write_image(small_model());
  return bytes;
}

Status validate(const std::vector<std::uint8_t>& bytes) {
  const std::vector<std::uint8_t> exact(bytes.begin(), bytes.end());
  return ImageView::from_bytes(exact).status();
}

struct Tally {
  int accepted = 0;
  int rejected = 0;
};

// The validator must accept exactly what the independent spec checker accepts. An accepted
// image must decode completely (every accessor, every index) and survive a rewrite.
void check_agreement(const std::vector<std::uint8_t>& bytes, Tally& tally) {
  const std::vector<std::uint8_t> exact(bytes.begin(), bytes.end());
  const Result<ImageView> view = ImageView::from_bytes(exact);
  const std::string violation = spec_violation(exact);
  CAPTURE(violation);
  CAPTURE(to_string(view.status()));
  REQUIRE(view.ok() == violation.empty());
  if (!view.ok()) {
    ++tally.rejected;
    return;
  }
  ++tally.accepted;
  const ModelData model = read_model_data(*view);
  std::vector<std::uint8_t> rewritten;
  REQUIRE_NOTHROW(rewritten = write_image(model));
  const Result<ImageView> again = ImageView::from_bytes(rewritten);
  REQUIRE(again.ok());
  CHECK(read_model_data(*again) == model);
}

std::uint32_t float_bits(float f) {
  return std::bit_cast<std::uint32_t>(f);
}

}  // namespace

TEST_CASE("the small image is small and valid") {
  const auto& bytes = small_image();
  MESSAGE("small image: " << bytes.size() << " bytes");
  CHECK(bytes.size() < 1024);
  CHECK(validate(bytes) == Status::kOk);
  CHECK(spec_violation(bytes) == "");
}

TEST_CASE("every single-byte corruption of the small image is rejected") {
  const auto& original = small_image();
  for (std::size_t i = 0; i < original.size(); ++i) {
    for (std::uint8_t mask : {std::uint8_t{0x01}, std::uint8_t{0xFF}}) {
      std::vector<std::uint8_t> bytes = original;
      bytes[i] ^= mask;
      const Status s = validate(bytes);
      CAPTURE(i);
      CAPTURE(int{mask});
      if (i < kVersionOffset) {
        CHECK(s == Status::kBadMagic);
      } else if (i < kTotalSizeOffset) {
        CHECK(s == Status::kBadVersion);
      } else if (i < kCrcOffset) {
        const bool larger = get_le(bytes, kTotalSizeOffset, 4) > bytes.size();
        CHECK(s == (larger ? Status::kTruncated : Status::kCorrupt));
      } else {
        CHECK(s == Status::kBadChecksum);
      }
    }
  }
}

TEST_CASE("every truncation of the small image is rejected") {
  const auto& original = small_image();
  for (std::size_t n = 0; n < original.size(); ++n) {
    const std::vector<std::uint8_t> prefix(original.begin(), original.begin() + n);
    CAPTURE(n);
    CHECK(validate(prefix) == Status::kTruncated);
  }
}

TEST_CASE("a truncation that also fixes up the size and CRC is rejected by the structure") {
  const auto& original = small_image();
  Tally tally;
  for (std::size_t n = kHeaderSize; n < original.size(); ++n) {
    std::vector<std::uint8_t> bytes(original.begin(), original.begin() + n);
    put_le(bytes, kTotalSizeOffset, n, 4);
    fix_crc(bytes);
    CAPTURE(n);
    CHECK(validate(bytes) != Status::kOk);
    check_agreement(bytes, tally);
  }
  CHECK(tally.accepted == 0);
}

TEST_CASE("byte flips with a recomputed CRC: accepted exactly when the image is still valid") {
  const auto& original = small_image();
  Tally tally;
  for (std::size_t i = 0; i < original.size(); ++i) {
    if (i >= kCrcOffset && i < kCrcOffset + 4) continue;
    for (int mask : {0x01, 0x02, 0x04, 0x08, 0x10, 0x20, 0x40, 0x80, 0xFF}) {
      std::vector<std::uint8_t> bytes = original;
      bytes[i] = static_cast<std::uint8_t>(bytes[i] ^ mask);
      fix_crc(bytes);
      CAPTURE(i);
      CAPTURE(mask);
      check_agreement(bytes, tally);
    }
  }
  MESSAGE("flips with CRC fixed: " << tally.accepted << " still valid, " << tally.rejected
                                   << " rejected");
  CHECK(tally.rejected > tally.accepted);  // most bytes are structure, not free data
  CHECK(tally.accepted > 0);               // weights, positions and names may change freely
}

TEST_CASE("every header and section-table word set to a boundary value") {
  const auto& original = small_image();
  const std::uint64_t total = original.size();
  Tally tally;
  for (std::size_t at = kSectionCountOffset;
       at + 4 <= kSectionTableOffset + kSectionCount * kSectionEntrySize; at += 4) {
    const std::uint64_t was = get_le(original, at, 4);
    for (std::uint64_t value :
         {std::uint64_t{0}, std::uint64_t{1}, std::uint64_t{7}, std::uint64_t{8},
          std::uint64_t{0xFF}, std::uint64_t{0x100}, std::uint64_t{0xFFFF}, std::uint64_t{0x10000},
          std::uint64_t{0x7FFFFFFF}, std::uint64_t{0xFFFFFFFF}, total, total - 8, total + 8,
          was + 1, was - 1, was + 8, was - 8}) {
      std::vector<std::uint8_t> bytes = original;
      put_le(bytes, at, value, 4);
      fix_crc(bytes);
      CAPTURE(at);
      CAPTURE(value);
      check_agreement(bytes, tally);
    }
  }
  CHECK(tally.rejected > 0);
}

TEST_CASE("every element of every table set to a boundary value") {
  const auto& original = small_image();
  const Result<ImageView> view = ImageView::from_bytes(original);
  REQUIRE(view.ok());
  Tally tally;
  for (std::size_t si = 0; si < kSectionCount; ++si) {
    const Section s = static_cast<Section>(si);
    const SectionInfo info = view->section(s);
    const std::uint64_t top = info.width == 8 ? ~0ull : (1ull << (8 * info.width)) - 1;
    for (std::uint32_t i = 0; i < info.count(); ++i) {
      const std::uint64_t was = element(original, s, i);
      for (std::uint64_t value : {std::uint64_t{0}, std::uint64_t{1}, was + 1, was - 1,
                                  std::uint64_t{0xFF}, top, top - 1}) {
        std::vector<std::uint8_t> bytes = original;
        patch_element(bytes, s, i, value & top);
        CAPTURE(kSectionSpecs[si].name);
        CAPTURE(i);
        CAPTURE(value);
        check_agreement(bytes, tally);
      }
    }
  }
  CHECK(tally.rejected > 0);
  CHECK(tally.accepted > 0);
}

TEST_CASE("random multi-byte corruptions with a recomputed CRC") {
  const auto& original = small_image();
  std::mt19937 rng(4);
  std::uniform_int_distribution<std::size_t> where(0, original.size() - 1);
  std::uniform_int_distribution<int> byte(0, 255), how_many(2, 6);
  Tally tally;
  for (int round = 0; round < 4000; ++round) {
    std::vector<std::uint8_t> bytes = original;
    const int n = how_many(rng);
    for (int k = 0; k < n; ++k) bytes[where(rng)] = static_cast<std::uint8_t>(byte(rng));
    fix_crc(bytes);
    CAPTURE(round);
    check_agreement(bytes, tally);
  }
  CHECK(tally.rejected > 0);
}

TEST_CASE("each kind of damage yields its status") {
  const auto& original = small_image();
  const std::size_t total = original.size();
  auto count_at = [](Count c) { return kCountsOffset + 4 * index(c); };
  auto entry = [](Section s) { return kSectionTableOffset + index(s) * kSectionEntrySize; };
  auto set_word = [](std::vector<std::uint8_t>& b, std::size_t at, std::uint64_t v,
                     std::size_t w = 4) {
    put_le(b, at, v, w);
    fix_crc(b);
  };
  struct Row {
    const char* what;
    std::function<void(std::vector<std::uint8_t>&)> damage;
    Status expected;
  };
  const std::vector<Row> rows = {
      {"magic", [](auto& b) { b[0] = 'X'; }, Status::kBadMagic},
      {"version 2", [&](auto& b) { set_word(b, kVersionOffset, 2, 2); }, Status::kBadVersion},
      {"unknown flag", [&](auto& b) { set_word(b, kFlagsOffset, 1, 2); }, Status::kBadVersion},
      {"checksum", [](auto& b) { b[500] ^= 1; }, Status::kBadChecksum},
      {"longer than announced", [](auto& b) { b.resize(b.size() + 8, 0); }, Status::kCorrupt},
      {"trailing zero padding",
       [&](auto& b) {
         b.resize(b.size() + 8, 0);
         set_word(b, kTotalSizeOffset, b.size());
       },
       Status::kOk},
      {"trailing non-zero padding",
       [&](auto& b) {
         b.resize(b.size() + 8, 0);
         b.back() = 1;
         set_word(b, kTotalSizeOffset, b.size());
       },
       Status::kCorrupt},
      {"size not a multiple of 8",
       [&](auto& b) {
         b.resize(b.size() + 4, 0);
         set_word(b, kTotalSizeOffset, b.size());
       },
       Status::kCorrupt},
      {"section count", [&](auto& b) { set_word(b, kSectionCountOffset, 26, 2); },
       Status::kCorrupt},
      {"product states over capacity",
       [&](auto& b) { set_word(b, count_at(Count::kProductStates), 8193); },
       Status::kCapacityExceeded},
      {"product edges over capacity",
       [&](auto& b) { set_word(b, count_at(Count::kProductEdges), 65537); },
       Status::kCapacityExceeded},
      {"fts and border edges over capacity",
       [&](auto& b) { set_word(b, count_at(Count::kBorderEdges), 8192); },
       Status::kCapacityExceeded},
      {"string count", [&](auto& b) { set_word(b, count_at(Count::kStrings), 12); },
       Status::kCorrupt},
      {"empty NBA", [&](auto& b) { set_word(b, count_at(Count::kBuchiStates), 0); },
       Status::kCorrupt},
      {"section id", [&](auto& b) { set_word(b, entry(Section::kRegionGlobal) + 9, 4, 1); },
       Status::kCorrupt},
      {"width 3", [&](auto& b) { set_word(b, entry(Section::kProductTargets) + 8, 3, 1); },
       Status::kCorrupt},
      {"width 2 with a one-byte length",
       [&](auto& b) { set_word(b, entry(Section::kProductTargets) + 8, 2, 1); }, Status::kCorrupt},
      {"float width 2", [&](auto& b) { set_word(b, entry(Section::kFtsWeights) + 8, 2, 1); },
       Status::kCorrupt},
      {"overlapping sections",
       [&](auto& b) {
         set_word(b, entry(Section::kProductWeights),
                  get_le(b, entry(Section::kProductTargets), 4));
       },
       Status::kCorrupt},
      {"misaligned section",
       [&](auto& b) {
         set_word(b, entry(Section::kProductOffsets),
                  get_le(b, entry(Section::kProductOffsets), 4) + 4);
       },
       Status::kCorrupt},
      {"section past the end", [&](auto& b) { set_word(b, entry(Section::kStartState), total); },
       Status::kOutOfRange},
      {"product target", [](auto& b) { patch_element(b, Section::kProductTargets, 0, 5); },
       Status::kOutOfRange},
      {"unsorted product offsets",
       [](auto& b) { patch_element(b, Section::kProductOffsets, 2, 1); }, Status::kCorrupt},
      {"product offsets short of the edge count",
       [](auto& b) { patch_element(b, Section::kProductOffsets, 5, 8); }, Status::kCorrupt},
      {"requirement index", [](auto& b) { patch_element(b, Section::kProductRequirements, 0, 2); },
       Status::kOutOfRange},
      {"couple-edge made ordinary",
       [](auto& b) { patch_element(b, Section::kProductRequirements, 2, 0xFF); }, Status::kOk},
      {"requirement on a local proposition",
       [](auto& b) { patch_element(b, Section::kRequirements, 1, kD); }, Status::kCorrupt},
      {"empty requirement", [](auto& b) { patch_element(b, Section::kRequirements, 0, 0); },
       Status::kCorrupt},
      {"state region", [](auto& b) { patch_element(b, Section::kStateRegion, 0, 3); },
       Status::kOutOfRange},
      {"state NBA state", [](auto& b) { patch_element(b, Section::kStateBuchi, 0, 2); },
       Status::kOutOfRange},
      {"acceptance differs from the NBA state",
       [](auto& b) { patch_element(b, Section::kAccepting, 0, 0b11001); }, Status::kCorrupt},
      {"accepting padding bit",
       [](auto& b) { patch_element(b, Section::kAccepting, 0, 0b10011000); }, Status::kCorrupt},
      {"NBA accepting padding bit",
       [](auto& b) { patch_element(b, Section::kBuchiAccepting, 0, 0b110); }, Status::kCorrupt},
      {"NBA target", [](auto& b) { patch_element(b, Section::kBuchiTargets, 0, 2); },
       Status::kOutOfRange},
      {"cube range past the cubes",
       [](auto& b) { patch_element(b, Section::kBuchiCubeOffsets, 4, 7); }, Status::kCorrupt},
      {"cube literal beyond the propositions",
       [](auto& b) { patch_element(b, Section::kCubes, 0, 1u << 4); }, Status::kOutOfRange},
      {"NBA initial state", [&](auto& b) { set_word(b, kBuchiInitialOffset, 2); },
       Status::kOutOfRange},
      {"NUL inside a string", [](auto& b) { patch_element(b, Section::kStringBytes, 0, 0); },
       Status::kCorrupt},
      {"missing terminator", [](auto& b) { patch_element(b, Section::kStringBytes, 10, 'x'); },
       Status::kCorrupt},
      {"string offset past the blob",
       [](auto& b) {
         patch_element(b, Section::kStringOffsets, 11, element(b, Section::kStringOffsets, 11) + 1);
       },
       Status::kOutOfRange},
      {"region global id", [](auto& b) { patch_element(b, Section::kRegionGlobal, 0, 20); },
       Status::kOutOfRange},
      {"border target", [](auto& b) { patch_element(b, Section::kBorderTo, 0, 20); },
       Status::kOutOfRange},
      {"border source", [](auto& b) { patch_element(b, Section::kBorderFrom, 0, 3); },
       Status::kOutOfRange},
      {"fts target", [](auto& b) { patch_element(b, Section::kFtsTargets, 6, 3); },
       Status::kOutOfRange},
      {"region labelled with a remote proposition",
       [](auto& b) { patch_element(b, Section::kRegionLabels, 0, kO); }, Status::kCorrupt},
      {"label beyond the propositions",
       [](auto& b) { patch_element(b, Section::kRegionLabels, 0, 1u << 4); }, Status::kOutOfRange},
      {"remote beyond the propositions", [&](auto& b) { set_word(b, kRemoteOffset, 1u << 10, 8); },
       Status::kOutOfRange},
      {"duplicate global proposition id",
       [](auto& b) { patch_element(b, Section::kPropGlobal, 1, 5); }, Status::kCorrupt},
      {"global proposition id 64", [](auto& b) { patch_element(b, Section::kPropGlobal, 0, 64); },
       Status::kOutOfRange},
      {"NaN weight", [](auto& b) { patch_element(b, Section::kProductWeights, 0, 0x7FC00000u); },
       Status::kCorrupt},
      {"negative weight",
       [](auto& b) { patch_element(b, Section::kFtsWeights, 1, float_bits(-1.0f)); },
       Status::kCorrupt},
      {"infinite position",
       [](auto& b) { patch_element(b, Section::kRegionXy, 0, float_bits(INFINITY)); },
       Status::kCorrupt},
      {"zero speed", [&](auto& b) { set_word(b, kSpeedOffset, 0); }, Status::kCorrupt},
      {"start state", [](auto& b) { patch_element(b, Section::kStartState, 0, 5); },
       Status::kOutOfRange},
      {"workspace of kMaxWorkspaceRegions",
       [&](auto& b) { set_word(b, kWorkspaceRegionsOffset, kMaxWorkspaceRegions); }, Status::kOk},
      {"workspace one above kMaxWorkspaceRegions",
       [&](auto& b) { set_word(b, kWorkspaceRegionsOffset, kMaxWorkspaceRegions + 1); },
       Status::kCapacityExceeded},
      {"group index 63", [&](auto& b) { set_word(b, kGroupIndexOffset, 63); }, Status::kOk},
      {"group index kMaxScenarioGroups",
       [&](auto& b) { set_word(b, kGroupIndexOffset, kMaxScenarioGroups); }, Status::kOutOfRange},
  };
  for (const Row& row : rows) {
    SUBCASE(row.what) {
      std::vector<std::uint8_t> bytes = original;
      row.damage(bytes);
      CHECK(validate(bytes) == row.expected);
      CHECK(spec_violation(bytes).empty() == (row.expected == Status::kOk));
    }
  }
}

TEST_CASE("a wider field than needed is read; a start agent index of kMaxAgents is not") {
  // The writer never emits either (it picks u8 here and refuses index 256), so widen the
  // start-agent field of the small image to u16 by hand: its two entries still end before the
  // next section starts.
  std::vector<std::uint8_t> bytes = small_image();
  const std::size_t e = kSectionTableOffset + index(Section::kStartAgent) * kSectionEntrySize;
  const std::size_t next = kSectionTableOffset + index(Section::kStartState) * kSectionEntrySize;
  const std::size_t at = get_le(bytes, e, 4);
  REQUIRE(bytes[e + 8] == 1);
  REQUIRE(at + 4 <= get_le(bytes, next, 4));
  put_le(bytes, e + 4, 4, 4);
  bytes[e + 8] = 2;
  put_le(bytes, at, 3, 2);
  put_le(bytes, at + 2, 255, 2);
  fix_crc(bytes);
  {
    const std::vector<std::uint8_t> exact = bytes;
    const Result<ImageView> view = ImageView::from_bytes(exact);
    REQUIRE(view.ok());
    CHECK(view->start_agent_index(0) == 3);
    CHECK(view->start_agent_index(1) == 255);
    CHECK(view->start_agent_name(1) == "c2");
  }
  put_le(bytes, at + 2, 256, 2);
  fix_crc(bytes);
  CHECK(validate(bytes) == Status::kOutOfRange);
  CHECK(spec_violation(bytes) != "");
}
