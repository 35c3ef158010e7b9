#include "host/run/rundir.h"

#include <fcntl.h>
#include <sodium.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "host/util/error.h"

namespace couplet::run {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kPreviousPrefix = "previous-";

// N of a `previous-N` entry, 0 for any other name.
unsigned long previous_number(const std::string& name) {
  if (name.rfind(kPreviousPrefix, 0) != 0 || name.size() == kPreviousPrefix.size()) return 0;
  unsigned long n = 0;
  for (std::size_t i = kPreviousPrefix.size(); i < name.size(); ++i) {
    if (name[i] < '0' || name[i] > '9' || n > 100000000) return 0;
    n = n * 10 + static_cast<unsigned long>(name[i] - '0');
  }
  return n;
}

}  // namespace

const std::vector<std::string>& run_entries() {
  static const std::vector<std::string> entries = {"trace.jsonl", "summary.json",  "verify.json",
                                                   "report.html", "scenario.json", "agents",
                                                   "logs"};
  return entries;
}

std::string set_aside_previous(const std::string& rundir, const std::vector<std::string>& entries) {
  std::error_code ec;
  const fs::path dir(rundir);
  std::vector<std::string> present;
  for (const auto& e : entries)
    if (fs::exists(fs::symlink_status(dir / e, ec))) present.push_back(e);
  if (present.empty()) return "";
  unsigned long last = 0;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    last = std::max(last, previous_number(entry.path().filename().string()));
  const fs::path to = dir / (std::string(kPreviousPrefix) + std::to_string(last + 1));
  fs::create_directory(to, ec);
  if (ec)
    throw UserError(to.string() + ": cannot set the earlier run's files aside: " + ec.message());
  for (const auto& e : present) {
    fs::rename(dir / e, to / e, ec);
    if (ec)
      throw UserError((dir / e).string() + ": cannot move it aside into " + to.string() + ": " +
                      ec.message());
  }
  return to.string();
}

bool write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return false;
    if (n == 0) {
      errno = EIO;
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  return true;
}

void write_file_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw UserError(tmp + ": cannot write: " + std::strerror(errno));
  if (!write_all(fd, text)) {
    const int err = errno;
    ::close(fd);
    ::unlink(tmp.c_str());
    throw UserError(tmp + ": cannot write: " + std::strerror(err));
  }
  const bool synced = ::fsync(fd) == 0;
  if (::close(fd) != 0 || !synced || ::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw UserError(path + ": cannot replace it: " + std::strerror(err));
  }
}

std::string json_text(const nlohmann::json& j, int indent) {
  return j.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string json_text(const nlohmann::ordered_json& j, int indent) {
  return j.dump(indent, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

std::string file_digest(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UserError(path + ": cannot be read");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::array<unsigned char, crypto_hash_sha256_BYTES> h{};
  crypto_hash_sha256(h.data(), reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size());
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out = "sha256:";
  for (const unsigned char b : h) {
    out += kHex[b >> 4];
    out += kHex[b & 15];
  }
  return out;
}

}  // namespace couplet::run
