// `couplet-agent`: the per-robot runtime. This entry point parses the command line and hands
// over to the runtime; it never throws.
#include <cstdio>
#include <cstring>

#include "couplet/version.h"

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--version") == 0) {
      std::printf("couplet-agent %s\n", couplet::kVersion);
      return 0;
    }
    if (std::strcmp(argv[i], "--info") == 0) {
      std::printf("couplet-agent %s\nidentity: (none: not deployed)\n", couplet::kVersion);
      return 0;
    }
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
      std::printf("usage: couplet-agent [--version | --info | --help]\n");
      return 0;
    }
  }
  std::fprintf(stderr, "couplet-agent: no deployment embedded (build one with couplet deploy)\n");
  return 2;
}
