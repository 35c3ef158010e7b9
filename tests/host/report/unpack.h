// Test helper: reads the report page's packed replay data back (the format of
// host/report/packed.h, as the page's script unpacks it), so tests compare what the page would
// draw with the timeline it came from.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace couplet::testing {

struct UnpackedLeg {
  double t0, t1;
  std::size_t from, to, model;
};
struct UnpackedSeg {
  double t0, t1;
  int state;
  std::string partners;
};
struct UnpackedMark {
  double t;
  std::string kind, text;
};
struct UnpackedAgent {
  std::string id;
  std::vector<UnpackedLeg> legs;
  std::vector<UnpackedSeg> segs;
  std::vector<UnpackedMark> marks;
};
struct UnpackedLink {
  long long requester, helper;
  double t0, t_reply, t1;  // t_reply < 0: no Reply
};
struct Unpacked {
  std::vector<UnpackedAgent> agents;
  std::vector<UnpackedLink> links;
};

inline Unpacked unpack(const nlohmann::json& d) {
  const double q = d["q"].get<double>(), duration = d["duration"].get<double>();
  const auto at = [q](long long n) { return static_cast<double>(n) * q; };
  Unpacked out;
  for (const auto& a : d["agents"]) {
    UnpackedAgent u;
    u.id = a["id"];
    const auto& L = a["legs"];
    long long t = 0;
    std::size_t to = a["start"], model = a["group"], li = 0;
    for (std::size_t i = 0; i < L.size();) {
      const long long t0 = t + L[i++].get<long long>();
      long long dur = L[i++];
      std::size_t from = to;
      if (dur < 0) {
        dur = -dur - 1;
        from = L[i++];
      }
      to = L[i++];
      if (li < a["lm"].size() && a["lm"][li][0] == u.legs.size()) model = a["lm"][li++][1];
      u.legs.push_back({at(t0), at(t0 + dur), from, to, model});
      t = t0 + dur;
    }
    t = 0;
    for (std::size_t i = 0; i + 1 < a["segs"].size(); i += 2) {
      t += a["segs"][i].get<long long>();
      if (!u.segs.empty()) u.segs.back().t1 = at(t);
      u.segs.push_back({at(t), duration, a["segs"][i + 1].get<int>(), ""});
    }
    for (const auto& p : a["partners"]) u.segs.at(p[0].get<std::size_t>()).partners = p[1];
    t = 0;
    for (std::size_t i = 0; i + 2 < a["marks"].size(); i += 3) {
      t += a["marks"][i].get<long long>();
      u.marks.push_back(
          {at(t), d["kinds"][a["marks"][i + 1].get<std::size_t>()][0], a["marks"][i + 2]});
    }
    out.agents.push_back(u);
  }
  long long t = 0;
  const auto& K = d["links"];
  for (std::size_t i = 0; i + 4 < K.size(); i += 5) {
    t += K[i + 2].get<long long>();
    const long long reply = K[i + 3];
    out.links.push_back({K[i], K[i + 1], at(t), reply < 0 ? -1.0 : at(t + reply),
                         at(t + K[i + 4].get<long long>())});
  }
  return out;
}

// The packed data of a report page (the <script id="cp-data"> element).
inline nlohmann::json page_data(const std::string& html) {
  const std::string open = "<script id=\"cp-data\" type=\"application/json\">";
  const auto start = html.find(open);
  if (start == std::string::npos) return nullptr;
  const auto body = start + open.size();
  return nlohmann::json::parse(html.substr(body, html.find("</script>", body) - body));
}

}  // namespace couplet::testing
