// An independent reading of the image layout documented in shared/image/format.h, written
// without ImageView: it decodes every table into vectors through bounds-checked reads and checks
// the documented rules. The corruption tests require ImageView::from_bytes to accept exactly the
// images this checker accepts.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "shared/core/crc32.h"

namespace couplet::image::testing {

// Returns "" for a valid image, else the first rule it breaks.
inline std::string spec_violation(const std::vector<std::uint8_t>& b) {
  auto rd = [&](std::size_t at, std::size_t width) {
    if (at + width > b.size() || at + width < at) throw std::out_of_range("read past the end");
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < width; ++i) v |= std::uint64_t{b[at + i]} << (8 * i);
    return v;
  };
  auto as_float = [](std::uint64_t bits) {
    const auto u = static_cast<std::uint32_t>(bits);
    float f;
    std::memcpy(&f, &u, 4);
    return f;
  };
  try {
    if (b.size() < 104) return "shorter than the header";
    const char magic[8] = {'C', 'P', 'L', 'T', 'I', 'M', 'G', 0};
    if (std::memcmp(b.data(), magic, 8) != 0) return "magic";
    if (rd(8, 2) != 1 || rd(10, 2) != 0) return "version or flags";
    const std::uint64_t total = rd(12, 4);
    if (total != b.size()) return "total size";
    std::vector<std::uint8_t> zeroed = b;
    std::memset(zeroed.data() + 16, 0, 4);
    if (couplet::crc32(zeroed) != rd(16, 4)) return "crc";
    if (rd(20, 2) != 27 || rd(22, 2) != 0) return "section count";
    if (total % 8 != 0) return "total not aligned";
    if (total < 104 + 27 * 12) return "no room for the section table";

    enum { P, R, F, BE, Q, QE, CU, S, E, RQ, ST, STR, SB };
    std::vector<std::uint64_t> c(13);
    for (std::size_t i = 0; i < 13; ++i) c[i] = rd(52 + 4 * i, 4);
    if (c[STR] != 2 + c[P] + c[R] + c[ST]) return "string count";
    if (c[Q] == 0) return "no NBA state";
    if (c[P] > 64 || c[R] > 1024 || c[F] + c[BE] > 8192 || c[Q] > 64 || c[QE] > 1024 ||
        c[CU] > 4096 || c[S] > 8192 || c[E] > 65536 || c[RQ] > 64 || c[ST] > 256 ||
        rd(48, 4) > (1u << 20))
      return "capacity";
    if (rd(24, 4) >= 64) return "group index";

    // Kind: 0 narrow unsigned, 1 f32, 2 u64, 3 bytes; and element count per section.
    struct Spec {
      int kind;
      std::uint64_t count;
    };
    const Spec spec[27] = {{0, c[STR] + 1},     {3, c[SB]},    {0, c[P]},     {0, c[R]},
                           {1, 2 * c[R]},       {2, c[R]},     {0, c[R] + 1}, {0, c[F]},
                           {1, c[F]},           {0, c[BE]},    {0, c[BE]},    {1, c[BE]},
                           {3, (c[Q] + 7) / 8}, {0, c[Q] + 1}, {0, c[QE]},    {0, c[QE] + 1},
                           {2, 2 * c[CU]},      {0, c[S]},     {0, c[S]},     {3, (c[S] + 7) / 8},
                           {0, c[S] + 1},       {0, c[E]},     {1, c[E]},     {3, c[E]},
                           {2, c[RQ]},          {0, c[ST]},    {0, c[ST]}};
    std::vector<bool> covered(b.size(), false);
    for (std::size_t i = 0; i < 104 + 27 * 12; ++i) covered[i] = true;
    std::vector<std::vector<std::uint64_t>> t(27);
    std::uint64_t previous_end = 104 + 27 * 12;  // sections follow the table
    for (std::size_t i = 0; i < 27; ++i) {
      const std::size_t e = 104 + 12 * i;
      const std::uint64_t off = rd(e, 4), len = rd(e + 4, 4), w = rd(e + 8, 1);
      if (rd(e + 9, 1) != i || rd(e + 10, 2) != 0) return "section id";
      const bool width_ok = spec[i].kind == 0   ? (w == 1 || w == 2 || w == 4)
                            : spec[i].kind == 1 ? w == 4
                            : spec[i].kind == 2 ? w == 8
                                                : w == 1;
      if (!width_ok) return "width";
      if (len != spec[i].count * w) return "section length";
      if (off % 8 != 0) return "alignment";
      if (off + len > total) return "section past the end";
      if (off < previous_end) return "overlap";
      for (std::uint64_t k = off; k < off + len; ++k) {
        if (covered[k]) return "overlap";
        covered[k] = true;
      }
      previous_end = off + len;
      for (std::uint64_t k = 0; k < spec[i].count; ++k) t[i].push_back(rd(off + k * w, w));
    }
    for (std::size_t k = 0; k < b.size(); ++k)
      if (!covered[k] && b[k] != 0) return "padding";

    const std::uint64_t mask = c[P] >= 64 ? ~0ull : (1ull << c[P]) - 1;
    const std::uint64_t remote = rd(40, 8), workspace = rd(48, 4);
    const float speed = as_float(rd(28, 4));
    if (!(std::isfinite(speed) && speed > 0)) return "speed";
    auto weight_ok = [&](std::uint64_t bits) {
      const float w = as_float(bits);
      return std::isfinite(w) && w >= 0;
    };
    auto csr_ok = [&](const std::vector<std::uint64_t>& off, std::uint64_t edges) {
      if (off.front() != 0 || off.back() != edges) return false;
      for (std::size_t i = 1; i < off.size(); ++i)
        if (off[i] < off[i - 1]) return false;
      return true;
    };
    auto bit = [&](const std::vector<std::uint64_t>& bits, std::uint64_t i) {
      return ((bits.at(i / 8) >> (i % 8)) & 1) != 0;
    };
    auto padding_ok = [&](const std::vector<std::uint64_t>& bits, std::uint64_t n) {
      for (std::uint64_t i = n; i < bits.size() * 8; ++i)
        if (bit(bits, i)) return false;
      return true;
    };

    // Strings: NUL-terminated, no NUL inside, tiling the blob.
    const auto& so = t[0];
    if (so.front() != 0 || so.back() != c[SB]) return "string offsets";
    for (std::size_t k = 0; k + 1 < so.size(); ++k) {
      if (so[k + 1] <= so[k] || so[k + 1] > c[SB]) return "string bounds";
      if (t[1].at(so[k + 1] - 1) != 0) return "string terminator";
      for (std::uint64_t j = so[k]; j + 1 < so[k + 1]; ++j)
        if (t[1].at(j) == 0) return "NUL inside a string";
    }
    if ((remote & ~mask) != 0) return "remote mask";
    std::uint64_t seen = 0;
    for (std::uint64_t g : t[2]) {
      if (g >= 64 || ((seen >> g) & 1)) return "global proposition id";
      seen |= 1ull << g;
    }
    for (std::uint64_t r = 0; r < c[R]; ++r) {
      if (t[3][r] >= workspace) return "region global id";
      if ((t[5][r] & ~mask) != 0 || (t[5][r] & remote) != 0) return "region labels";
      if (!std::isfinite(as_float(t[4][2 * r])) || !std::isfinite(as_float(t[4][2 * r + 1])))
        return "region position";
    }
    if (!csr_ok(t[6], c[F])) return "fts offsets";
    for (std::uint64_t e = 0; e < c[F]; ++e)
      if (t[7][e] >= c[R] || !weight_ok(t[8][e])) return "fts edge";
    for (std::uint64_t e = 0; e < c[BE]; ++e)
      if (t[9][e] >= c[R] || t[10][e] >= workspace || !weight_ok(t[11][e])) return "border edge";
    if (rd(36, 4) >= c[Q]) return "NBA initial";
    if (!padding_ok(t[12], c[Q])) return "NBA accepting padding";
    if (!csr_ok(t[13], c[QE])) return "NBA offsets";
    for (std::uint64_t e = 0; e < c[QE]; ++e)
      if (t[14][e] >= c[Q]) return "NBA target";
    if (!csr_ok(t[15], c[CU])) return "cube offsets";
    for (std::uint64_t x : t[16])
      if ((x & ~mask) != 0) return "cube literal";
    for (std::uint64_t s = 0; s < c[S]; ++s) {
      if (t[17][s] >= c[R] || t[18][s] >= c[Q]) return "product state";
      if (bit(t[19], s) != bit(t[12], t[18][s])) return "product acceptance";
    }
    if (!padding_ok(t[19], c[S])) return "accepting padding";
    if (!csr_ok(t[20], c[E])) return "product offsets";
    for (std::uint64_t e = 0; e < c[E]; ++e) {
      if (t[21][e] >= c[S] || !weight_ok(t[22][e])) return "product edge";
      if (t[23][e] != 0xFF && t[23][e] >= c[RQ]) return "requirement index";
    }
    for (std::uint64_t tau : t[24])
      if (tau == 0 || (tau & ~remote) != 0) return "requirement set";
    for (std::uint64_t i = 0; i < c[ST]; ++i)
      if (t[25][i] >= 256 || t[26][i] >= c[S]) return "start";
    return "";
  } catch (const std::out_of_range&) {
    return "read past the end";
  }
}

}  // namespace couplet::image::testing
