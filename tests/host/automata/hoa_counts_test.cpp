// The HOA reader's counts against its capacities: a second AP: header cannot take the
// propositions past 64, and a States: count above kMaxHoaStates is refused before the reader
// allocates anything per state.
#include <doctest/doctest.h>

#include <string>

#include "host/automata/hoa.h"
#include "host/util/error.h"

using namespace couplet;
using namespace couplet::automata;

namespace {

std::string ap_header(int n, char prefix) {
  std::string out = "AP: " + std::to_string(n);
  for (int i = 0; i < n; ++i) out += " \"" + std::string(1, prefix) + std::to_string(i) + "\"";
  return out + "\n";
}

std::string error_of(const std::string& text) {
  try {
    (void)read_hoa(text);
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

const char* const kBody = "Acceptance: 1 Inf(0)\n--BODY--\nState: 0\n[t] 0\n--END--\n";

}  // namespace

TEST_CASE("64 propositions in one AP: header are read; a second AP: header is refused") {
  const std::string head = "HOA: v1\nStates: 1\nStart: 0\n";
  const Buchi b = read_hoa(head + ap_header(64, 'p') + kBody);
  CHECK(b.props.size() == 64);
  const std::string twice = error_of(head + ap_header(64, 'p') + ap_header(1, 'q') + kBody);
  CHECK(twice.find("only one AP: header is allowed") != std::string::npos);
  CHECK(error_of(head + ap_header(0, 'p') + ap_header(0, 'q') + kBody).find("only one AP:") !=
        std::string::npos);
  CHECK(error_of(head + ap_header(65, 'p') + kBody).find("at most 64 atomic propositions") !=
        std::string::npos);
}

TEST_CASE("a States: count one above kMaxHoaStates is refused; kMaxHoaStates is read") {
  const auto hoa = [](std::size_t states) {
    return "HOA: v1\nStates: " + std::to_string(states) + "\nStart: 0\nAP: 0\n" + kBody;
  };
  CHECK(read_hoa(hoa(kMaxHoaStates)).state_count() == kMaxHoaStates);
  const std::string over = error_of(hoa(kMaxHoaStates + 1));
  CHECK(over.find("at most 1048576 states are supported, not 1048577") != std::string::npos);
  CHECK(error_of(hoa(1'000'000'000)).find("states are supported") != std::string::npos);
}
