// `couplet-agent`: the per-robot runtime. This entry point parses the command line and hands
// over to the runtime; it never throws.
#include <cstdio>
#include <cstring>

#include "couplet/version.h"
#include "firmware/boot/embedded.h"

namespace {

int print_info() {
  std::printf("couplet-agent %s\n", couplet::kVersion);
  auto dep = couplet::firmware::load_embedded();
  if (!dep.ok()) {
    if (dep.status() == couplet::Status::kNotFound) {
      std::printf("identity: none (not deployed; build agents with couplet deploy)\n");
      return 0;
    }
    std::fprintf(stderr, "couplet-agent: embedded deployment is invalid: %s\n",
                 couplet::to_string(dep.status()));
    return 2;
  }
  const auto& d = *dep;
  const auto& me = d.peer(d.self());
  const auto id = couplet::deploy::name_view(me.id, couplet::deploy::kNameBytes);
  const auto& g = d.group(me.group);
  const auto group = couplet::deploy::name_view(g.name, couplet::deploy::kNameBytes);
  std::printf("identity: %.*s (agent %u of %u), group %.*s\n", static_cast<int>(id.size()),
              id.data(), d.self(), d.agent_count(), static_cast<int>(group.size()), group.data());
  std::printf("images: %zu\n", d.image_count());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--version") == 0) {
      std::printf("couplet-agent %s\n", couplet::kVersion);
      return 0;
    }
    if (std::strcmp(argv[i], "--info") == 0) return print_info();
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
      std::printf("usage: couplet-agent [--version | --info | --help]\n");
      return 0;
    }
  }
  std::fprintf(stderr, "couplet-agent: no deployment embedded (build one with couplet deploy)\n");
  return 2;
}
