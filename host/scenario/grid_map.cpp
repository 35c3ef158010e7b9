#include "host/scenario/grid_map.h"

#include <cmath>
#include <cstdint>
#include <limits>

#include "host/scenario/input_file.h"
#include "host/util/error.h"
#include "host/util/text.h"

namespace couplet::scenario {

namespace {

// One line of the file without its terminator, with its 1-based number.
struct Line {
  std::string_view text;
  std::size_t number = 0;
};

class LineReader {
 public:
  explicit LineReader(std::string_view text) : text_(text) {}

  bool next(Line& line) {
    if (pos_ >= text_.size()) return false;
    std::size_t end = text_.find('\n', pos_);
    if (end == std::string_view::npos) end = text_.size();
    std::string_view t = text_.substr(pos_, end - pos_);
    if (!t.empty() && t.back() == '\r') t.remove_suffix(1);  // CRLF files
    pos_ = end + 1;
    line = {t, ++number_};
    return true;
  }
  // Number of the line the next call would return (for "file ends" messages).
  [[nodiscard]] std::size_t next_number() const { return number_ + 1; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t number_ = 0;
};

bool is_blank(char c) {
  return c == ' ' || c == '\t';
}

bool is_blank_line(std::string_view s) {
  for (char c : s)
    if (!is_blank(c)) return false;
  return true;
}

// Splits a header line into whitespace-separated words, remembering each word's column.
struct Word {
  std::string_view text;
  std::size_t column = 1;
};

std::vector<Word> words_of(std::string_view s) {
  std::vector<Word> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && is_blank(s[i])) ++i;
    const std::size_t start = i;
    while (i < s.size() && !is_blank(s[i])) ++i;
    if (i > start) out.push_back({s.substr(start, i - start), start + 1});
  }
  return out;
}

std::string quoted(std::string_view s) {
  return quoted_excerpt(s, 40);
}

std::string describe_char(char ch) {
  const auto c = static_cast<unsigned char>(ch);
  if (c == ' ') return "' ' (space)";
  if (c == '\t') return "'\\t' (tab)";
  if (c < 0x20 || c >= 0x7f) {
    static const char* hex = "0123456789abcdef";
    return std::string("byte 0x") + hex[c >> 4] + hex[c & 15];
  }
  return std::string("'") + static_cast<char>(c) + "'";
}

class MapParser {
 public:
  MapParser(std::string_view text, const std::string& path) : lines_(text), path_(path) {}

  GridMap parse() {
    expect_type();
    bool have_height = false;
    bool have_width = false;
    // `height` and `width` in either order, then `map`.
    while (true) {
      Line line;
      if (!lines_.next(line)) {
        fail(lines_.next_number(), 1, "expected 'height', 'width' or 'map', found the end of file");
      }
      const auto words = words_of(line.text);
      if (words.empty())
        fail(line.number, 1, "expected 'height', 'width' or 'map', found a blank line");
      const auto& key = words[0];
      if (key.text == "map") {
        if (words.size() > 1) fail(line.number, words[1].column, "expected nothing after 'map'");
        if (!have_height) fail(line.number, 1, "expected a 'height' line before 'map'");
        if (!have_width) fail(line.number, 1, "expected a 'width' line before 'map'");
        break;
      }
      if (key.text == "height" || key.text == "width") {
        const bool is_height = key.text == "height";
        if (is_height ? have_height : have_width) {
          fail(line.number, 1, "'" + std::string(key.text) + "' given twice");
        }
        const int value = dimension(line, words, key.text);
        (is_height ? map_.height : map_.width) = value;
        (is_height ? have_height : have_width) = true;
        continue;
      }
      fail(line.number, key.column,
           "expected 'height', 'width' or 'map', found " + quoted(key.text));
    }
    read_rows();
    return std::move(map_);
  }

 private:
  [[noreturn]] void fail(std::size_t line, std::size_t column, const std::string& what) const {
    throw UserError(path_ + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " +
                    what);
  }

  void expect_type() {
    Line line;
    if (!lines_.next(line)) fail(1, 1, "expected 'type octile', found an empty file");
    const auto words = words_of(line.text);
    if (words.empty() || words[0].text != "type") {
      fail(line.number, words.empty() ? 1 : words[0].column,
           "expected 'type octile' (a MovingAI .map header)");
    }
    if (words.size() < 2 || words[1].text != "octile") {
      fail(line.number, words.size() < 2 ? line.text.size() + 1 : words[1].column,
           "expected map type 'octile'" +
               (words.size() < 2 ? std::string() : ", found " + quoted(words[1].text)));
    }
    if (words.size() > 2)
      fail(line.number, words[2].column, "expected nothing after 'type octile'");
  }

  int dimension(const Line& line, const std::vector<Word>& words, std::string_view key) const {
    const std::string k(key);
    if (words.size() < 2) {
      fail(line.number, line.text.size() + 1, "expected a number of cells after '" + k + "'");
    }
    if (words.size() > 2) fail(line.number, words[2].column, "expected nothing after the " + k);
    const Word& w = words[1];
    std::uint64_t v = 0;
    for (char c : w.text) {
      if (c < '0' || c > '9') {
        fail(line.number, w.column,
             "expected a positive integer " + k + ", found " + quoted(w.text));
      }
      v = v * 10 + static_cast<std::uint64_t>(c - '0');
      if (v > static_cast<std::uint64_t>(kMaxGridSide)) {
        fail(line.number, w.column,
             k + " " + std::string(w.text) + " is too large (at most " +
                 std::to_string(kMaxGridSide) + " cells)");
      }
    }
    if (v == 0) fail(line.number, w.column, "expected a positive " + k + ", found 0");
    return static_cast<int>(v);
  }

  void read_rows() {
    const auto h = static_cast<std::size_t>(map_.height);
    const auto w = static_cast<std::size_t>(map_.width);
    map_.rows.reserve(h);
    map_.blocked.reserve(h);
    for (std::size_t r = 0; r < h; ++r) {
      Line line;
      if (!lines_.next(line)) {
        fail(lines_.next_number(), 1,
             "expected " + std::to_string(h) + " map rows (height " + std::to_string(h) +
                 "), found " + std::to_string(r) + " before the end of file");
      }
      const std::string_view row = line.text;
      const std::size_t n = std::min(row.size(), w);
      std::vector<bool> blocked(w, false);
      for (std::size_t c = 0; c < n; ++c) {
        if (!is_map_char(row[c])) {
          fail(line.number, c + 1,
               "unknown map character " + describe_char(row[c]) +
                   " (expected one of . G S free, @ O T W blocked)");
        }
        blocked[c] = !is_free_map_char(row[c]);
        if (!blocked[c]) ++map_.free_cells;
      }
      if (row.size() < w) {
        fail(line.number, row.size() + 1,
             "map row " + std::to_string(r) + " has " + std::to_string(row.size()) +
                 " cells, expected " + std::to_string(w) + " (width " + std::to_string(w) + ")");
      }
      if (row.size() > w) {
        fail(line.number, w + 1,
             "map row " + std::to_string(r) + " has " + std::to_string(row.size()) +
                 " cells, expected " + std::to_string(w) + " (width " + std::to_string(w) + ")");
      }
      map_.rows.emplace_back(row);
      map_.blocked.push_back(std::move(blocked));
      if (map_.free_cells > kMaxGridFreeCells) {
        fail(line.number, 1,
             "the map has more than " + std::to_string(kMaxGridFreeCells) +
                 " free cells (the limit on grid regions)");
      }
    }
    Line extra;
    while (lines_.next(extra)) {
      if (!is_blank_line(extra.text)) {
        fail(extra.number, 1,
             "expected " + std::to_string(h) + " map rows (height " + std::to_string(h) +
                 "), found more");
      }
    }
  }

  LineReader lines_;
  const std::string& path_;
  GridMap map_;
};

}  // namespace

bool is_free_map_char(char c) {
  return c == '.' || c == 'G' || c == 'S';
}

bool is_map_char(char c) {
  return is_free_map_char(c) || c == '@' || c == 'O' || c == 'T' || c == 'W';
}

GridMap parse_grid_map(std::string_view text, const std::string& path_for_messages) {
  return MapParser(text, path_for_messages).parse();
}

GridMap read_grid_map(const std::string& path) {
  return parse_grid_map(read_input_file(path, "map file"), path);
}

std::string grid_region_id(int row, int col) {
  std::string id = "r";  // appended piecewise: GCC 12 warns falsely on "r" + to_string(...)
  id += std::to_string(row);
  id += 'c';
  id += std::to_string(col);
  return id;
}

void grid_to_workspace(const GridMap& map, int connectivity, double cell_size, Workspace& ws) {
  ws.regions.clear();
  ws.edges.clear();
  ws.index.clear();
  ws.cells.clear();
  ws.grid_height = map.height;
  ws.grid_width = map.width;
  ws.cell_size = cell_size;
  ws.blocked = map.blocked;

  constexpr RegionId kNone = std::numeric_limits<RegionId>::max();
  const auto w = static_cast<std::size_t>(map.width);
  std::vector<RegionId> id_of(static_cast<std::size_t>(map.height) * w, kNone);
  ws.regions.reserve(map.free_cells);
  ws.cells.reserve(map.free_cells);
  ws.index.reserve(map.free_cells);
  for (int r = 0; r < map.height; ++r) {
    for (int c = 0; c < map.width; ++c) {
      if (map.blocked[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)]) continue;
      const auto id = static_cast<RegionId>(ws.regions.size());
      id_of[static_cast<std::size_t>(r) * w + static_cast<std::size_t>(c)] = id;
      Region region;
      region.id = grid_region_id(r, c);
      region.pos = {(c + 0.5) * cell_size, (r + 0.5) * cell_size};
      ws.index.emplace(region.id, id);
      ws.regions.push_back(std::move(region));
      ws.cells.push_back({r, c});
    }
  }

  auto at = [&](int r, int c) -> RegionId {
    if (r < 0 || c < 0 || r >= map.height || c >= map.width) return kNone;
    return id_of[static_cast<std::size_t>(r) * w + static_cast<std::size_t>(c)];
  };
  const double diagonal = std::sqrt(2.0) * cell_size;
  for (int r = 0; r < map.height; ++r) {
    for (int c = 0; c < map.width; ++c) {
      const RegionId here = at(r, c);
      if (here == kNone) continue;
      // Each undirected edge once: to the right and downwards (and the two lower diagonals).
      if (const RegionId right = at(r, c + 1); right != kNone) {
        ws.edges.push_back({here, right, cell_size, false});
      }
      if (const RegionId down = at(r + 1, c); down != kNone) {
        ws.edges.push_back({here, down, cell_size, false});
      }
      if (connectivity != 8) continue;
      const bool down_free = at(r + 1, c) != kNone;
      if (const RegionId dr = at(r + 1, c + 1); dr != kNone && down_free && at(r, c + 1) != kNone) {
        ws.edges.push_back({here, dr, diagonal, false});
      }
      if (const RegionId dl = at(r + 1, c - 1); dl != kNone && down_free && at(r, c - 1) != kNone) {
        ws.edges.push_back({here, dl, diagonal, false});
      }
    }
  }
}

}  // namespace couplet::scenario
