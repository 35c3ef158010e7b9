#include "host/deploy/agents.h"

#include <sys/stat.h>
#include <unistd.h>

#include <climits>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "host/util/error.h"

namespace couplet::deploy {

std::string find_agent_binary() {
  if (const char* env = std::getenv("COUPLET_AGENT"); env != nullptr && *env != '\0') {
    if (!std::filesystem::exists(env))
      throw UserError(std::string("COUPLET_AGENT names '") + env + "', which does not exist");
    return env;
  }
  char self[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  if (n > 0) {
    self[n] = '\0';
    const auto candidate = std::filesystem::path(self).parent_path() / "couplet-agent";
    if (std::filesystem::exists(candidate)) return candidate.string();
  }
  throw UserError(
      "cannot find couplet-agent next to couplet; build it or set COUPLET_AGENT to its path");
}

std::vector<AgentBinary> write_agents(const std::string& dir, const std::string& agent_binary,
                                      const std::vector<RecordInput>& records) {
  std::ifstream in(agent_binary, std::ios::binary);
  if (!in) throw UserError(agent_binary + ": cannot read the agent binary");
  const std::vector<std::uint8_t> base((std::istreambuf_iterator<char>(in)),
                                       std::istreambuf_iterator<char>());
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw UserError(dir + ": cannot create directory: " + ec.message());
  std::vector<AgentBinary> out;
  for (const auto& rec : records) {
    const auto bytes = write_record(rec);
    auto binary = base;
    patch_binary(binary, bytes);
    const auto& id = rec.peers.at(rec.agent_index).id;
    const std::string path = (std::filesystem::path(dir) / id).string();
    const std::string tmp = path + ".tmp";
    {
      std::ofstream o(tmp, std::ios::binary | std::ios::trunc);
      o.write(reinterpret_cast<const char*>(binary.data()),
              static_cast<std::streamsize>(binary.size()));
      if (!o) throw UserError(tmp + ": cannot write the agent binary");
    }
    ::chmod(tmp.c_str(), 0755);
    std::filesystem::rename(tmp, path, ec);
    if (ec) throw UserError(path + ": cannot write: " + ec.message());
    out.push_back({id, path});
  }
  return out;
}

}  // namespace couplet::deploy
