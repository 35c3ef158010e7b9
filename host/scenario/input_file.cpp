#include "host/scenario/input_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "host/util/error.h"

namespace couplet::scenario {

namespace fs = std::filesystem;

std::string read_input_file(const std::string& path, const std::string& what,
                            std::size_t max_bytes) {
  const std::string name = what + " '" + path + "'";
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status)) {
    throw UserError("cannot read " + name + ": " +
                    (ec ? ec.message() : std::string("no such file")));
  }
  if (fs::is_directory(status)) throw UserError("cannot read " + name + ": it is a directory");
  if (!fs::is_regular_file(status)) {
    throw UserError("cannot read " + name + ": not a regular file");
  }
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw UserError("cannot read " + name + ": " + ec.message());
  if (size > max_bytes) {
    throw UserError(name + " is too large: " + std::to_string(size) + " bytes (the limit is " +
                    std::to_string(max_bytes >> 20) + " MiB)");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UserError("cannot read " + name + ": " + std::strerror(errno));
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  if (in.gcount() != static_cast<std::streamsize>(size)) {
    throw UserError("cannot read " + name + ": short read");
  }
  return text;
}

TextPosition position_of(const std::string& text, std::size_t offset) {
  TextPosition p;
  const std::size_t end = offset < text.size() ? offset : text.size();
  for (std::size_t i = 0; i < end; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n') {
      ++p.line;
      p.column = 1;
    } else if ((c & 0xC0) != 0x80) {  // count code points, not UTF-8 continuation bytes
      ++p.column;
    }
  }
  return p;
}

}  // namespace couplet::scenario
