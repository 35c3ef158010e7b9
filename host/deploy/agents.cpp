#include "host/deploy/agents.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <sodium.h>

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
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

namespace {

constexpr const char* kHostKeyHeader = "couplet-host-key-v1";

// Creates `path` with `mode` from the start (no moment where others could open it), writes
// `bytes` and closes it. Throws UserError.
void write_private(const std::string& path, const void* bytes, std::size_t size, mode_t mode) {
  ::unlink(path.c_str());
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, mode);
  if (fd < 0) throw UserError(path + ": cannot create: " + std::strerror(errno));
  const auto* p = static_cast<const char*>(bytes);
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(fd, p + done, size - done);
    if (n <= 0) {
      ::close(fd);
      throw UserError(path + ": cannot write: " + std::strerror(errno));
    }
    done += static_cast<std::size_t>(n);
  }
  // The umask may have taken bits away; put back exactly `mode` (never more).
  const bool ok = ::fchmod(fd, mode) == 0;
  if (::close(fd) != 0 || !ok) throw UserError(path + ": cannot write: " + std::strerror(errno));
}

}  // namespace

std::string write_host_key(const std::string& dir, const wire::KeyPair& host) {
  std::string text = std::string(kHostKeyHeader) + "\n";
  char hex[2 * wire::kSecretKeySize + 1];
  sodium_bin2hex(hex, sizeof hex, host.secret_key.bytes.data(), host.secret_key.bytes.size());
  text += hex;
  text += "\n";
  sodium_memzero(hex, sizeof hex);
  const std::string path = (std::filesystem::path(dir) / kHostKeyFile).string();
  write_private(path, text.data(), text.size(), 0600);
  sodium_memzero(text.data(), text.size());
  return path;
}

wire::KeyPair read_host_key(const std::string& dir) {
  const std::string path = (std::filesystem::path(dir) / kHostKeyFile).string();
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    throw UserError(path + ": the host's key is missing (deploy again with couplet deploy)");
  if ((st.st_mode & 077) != 0)
    throw UserError(path + ": the host's secret key is readable by others (mode " +
                    std::to_string((st.st_mode >> 6) & 7) + std::to_string((st.st_mode >> 3) & 7) +
                    std::to_string(st.st_mode & 7) + "); it must be 0600");
  std::ifstream in(path);
  std::string header, hex;
  std::getline(in, header);
  std::getline(in, hex);
  wire::KeyPair k;
  std::size_t n = 0;
  const bool ok = header == kHostKeyHeader && hex.size() == 2 * wire::kSecretKeySize &&
                  sodium_hex2bin(k.secret_key.bytes.data(), k.secret_key.bytes.size(), hex.data(),
                                 hex.size(), nullptr, &n, nullptr) == 0 &&
                  n == wire::kSecretKeySize;
  sodium_memzero(hex.data(), hex.size());
  if (!ok) throw UserError(path + ": not a couplet host key file");
  const Result<wire::PublicKey> pk = wire::public_key_of(k.secret_key);
  if (!pk.ok()) throw UserError(path + ": not a usable X25519 secret key");
  k.public_key = *pk;
  return k;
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
    write_private(tmp, binary.data(), binary.size(), 0700);
    sodium_memzero(binary.data(), binary.size());
    std::filesystem::rename(tmp, path, ec);
    if (ec) throw UserError(path + ": cannot write: " + ec.message());
    out.push_back({id, path});
  }
  return out;
}

}  // namespace couplet::deploy
