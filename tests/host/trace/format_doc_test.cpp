// docs/trace-format.md cannot drift from the code: its tables of events, fields, types and enum
// values are read and compared with host/trace's own description, both ways.
#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "host/trace/describe.h"

namespace couplet {
namespace {

// heading → the first two cells of each table row under it (backticks removed).
using Rows = std::vector<std::pair<std::string, std::string>>;

std::string unquote(std::string s) {
  const auto b = s.find_first_not_of(' ');
  const auto e = s.find_last_not_of(' ');
  s = b == std::string::npos ? "" : s.substr(b, e - b + 1);
  if (s.size() >= 2 && s.front() == '`' && s.back() == '`') s = s.substr(1, s.size() - 2);
  return s;
}

std::map<std::string, Rows> doc_tables() {
  std::ifstream in(COUPLET_SOURCE_DIR "/docs/trace-format.md");
  REQUIRE(in);
  std::map<std::string, Rows> out;
  std::string heading;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("### ", 0) == 0) {
      heading = unquote(line.substr(4));
      REQUIRE_MESSAGE(out.count(heading) == 0, "two sections " << heading);
      out[heading];
      continue;
    }
    if (heading.empty() || line.rfind("| `", 0) != 0) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line.substr(1));
    for (std::string c; std::getline(ss, c, '|');) cells.push_back(unquote(c));
    REQUIRE(cells.size() >= 2);
    out[heading].emplace_back(cells[0], cells[1]);
  }
  return out;
}

Rows code_rows(const std::vector<trace::FieldInfo>& fields) {
  Rows rows;
  for (const auto& f : fields) rows.emplace_back(f.name, f.cell);
  return rows;
}

}  // namespace

TEST_CASE("docs/trace-format.md lists exactly the code's events, fields and types, in order") {
  auto doc = doc_tables();
  CHECK(doc["common"] == code_rows(trace::common_fields()));
  doc.erase("common");
  for (const auto& e : trace::events()) {
    INFO("event " << e.name);
    REQUIRE(doc.count(e.name) == 1);
    CHECK(doc[e.name] == code_rows(e.fields));
    doc.erase(e.name);
  }
  for (const auto& e : trace::enums()) {
    INFO("enum " << e.name);
    const std::string heading = "enum " + e.name;
    REQUIRE(doc.count(heading) == 1);
    Rows rows;
    for (std::size_t v = 0; v < e.values.size(); ++v)
      rows.emplace_back(e.values[v], std::to_string(v));
    CHECK(doc[heading] == rows);
    doc.erase(heading);
  }
  // Whatever is left documents something the code does not have.
  for (const auto& [heading, rows] : doc) CHECK_MESSAGE(false, "not in the code: " << heading);
}

TEST_CASE("every field type the code uses is one the document explains") {
  std::vector<std::string> known = {"string", "integer", "number", "boolean", "string[]", "counts"};
  for (const auto& e : trace::enums()) known.push_back(e.name);
  for (const auto& e : trace::events())
    for (const auto& f : e.fields) {
      INFO(e.name << "/" << f.name);
      CHECK(std::find(known.begin(), known.end(), f.type) != known.end());
    }
}

}  // namespace couplet
