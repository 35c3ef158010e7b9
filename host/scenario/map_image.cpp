#include "host/scenario/map_image.h"

#include <png.h>

#include <cstring>
#include <memory>

#include "host/scenario/input_file.h"
#include "host/util/error.h"

namespace couplet::scenario {

namespace {

class PgmParser {
 public:
  PgmParser(const std::string& bytes, const std::string& path) : b_(bytes), path_(path) {}

  MapImage parse() {
    if (b_.size() < 2 || b_[0] != 'P' || (b_[1] != '5' && b_[1] != '2'))
      fail("expected a PGM image (magic number P5 or P2)");
    const bool plain = b_[1] == '2';
    pos_ = 2;
    MapImage img;
    img.width = static_cast<int>(header_number("width", kMaxImageSide));
    img.height = static_cast<int>(header_number("height", kMaxImageSide));
    const auto maxval = header_number("maximum grey value", 65535);
    const std::size_t n =
        static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height);
    if (n > kMaxImagePixels) {
      fail("the image has " + std::to_string(n) + " pixels, more than the limit of " +
           std::to_string(kMaxImagePixels));
    }
    img.data.resize(n);
    const auto scale = [&](unsigned long v) {
      return static_cast<std::uint8_t>((v * 255 + maxval / 2) / maxval);
    };
    if (plain) {
      for (std::size_t i = 0; i < n; ++i) {
        const unsigned long v = sample(i, n, maxval);
        img.data[i] = scale(v);
      }
      return img;
    }
    // One whitespace byte ends the header of a binary PGM; the samples follow.
    ++pos_;
    const std::size_t bytes_per = maxval > 255 ? 2 : 1;
    const std::size_t have = b_.size() > pos_ ? b_.size() - pos_ : 0;
    if (have < n * bytes_per) {
      fail("expected " + std::to_string(n * bytes_per) + " bytes of pixels (" +
           std::to_string(img.width) + " x " + std::to_string(img.height) + "), found " +
           std::to_string(have));
    }
    for (std::size_t i = 0; i < n; ++i) {
      unsigned long v = static_cast<unsigned char>(b_[pos_ + i * bytes_per]);
      if (bytes_per == 2) v = v << 8 | static_cast<unsigned char>(b_[pos_ + i * 2 + 1]);
      if (v > maxval) fail("pixel " + std::to_string(i) + " is above the maximum grey value");
      img.data[i] = scale(v);
    }
    return img;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw UserError(path_ + ": " + what); }

  void skip_space_and_comments() {
    while (pos_ < b_.size()) {
      const char c = b_[pos_];
      if (c == '#') {
        while (pos_ < b_.size() && b_[pos_] != '\n') ++pos_;
      } else if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f') {
        ++pos_;
      } else {
        return;
      }
    }
  }

  // A decimal number after whitespace; nullopt-free: fails with `what` when absent.
  unsigned long number(const std::string& what, unsigned long max) {
    skip_space_and_comments();
    const std::size_t start = pos_;
    unsigned long v = 0;
    while (pos_ < b_.size() && b_[pos_] >= '0' && b_[pos_] <= '9') {
      v = v * 10 + static_cast<unsigned long>(b_[pos_] - '0');
      if (v > max) fail("the " + what + " is above " + std::to_string(max));
      ++pos_;
    }
    if (pos_ == start) fail("expected the " + what + " (a decimal number)");
    return v;
  }

  unsigned long header_number(const std::string& what, unsigned long max) {
    const unsigned long v = number(what + " in the PGM header", max);
    if (v == 0) fail("expected a positive " + what + " in the PGM header, got 0");
    return v;
  }

  unsigned long sample(std::size_t i, std::size_t n, unsigned long maxval) {
    skip_space_and_comments();
    if (pos_ >= b_.size()) {
      fail("expected " + std::to_string(n) + " pixels, found " + std::to_string(i) +
           " before the end of file");
    }
    const unsigned long v = number("pixel " + std::to_string(i), maxval);
    return v;
  }

  const std::string& b_;
  const std::string& path_;
  std::size_t pos_ = 0;
};

bool is_png(const std::string& bytes) {
  static const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  return bytes.size() >= 8 && std::memcmp(bytes.data(), sig, 8) == 0;
}

MapImage parse_png(const std::string& bytes, const std::string& path) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  // The image struct owns libpng state until finish_read or free; free it on every exit path.
  const auto release = [](png_image* i) { png_image_free(i); };
  std::unique_ptr<png_image, decltype(release)> guard(&image, release);
  if (!png_image_begin_read_from_memory(&image, bytes.data(), bytes.size()))
    throw UserError(path + ": bad PNG image: " + image.message);
  if (image.width == 0 || image.height == 0 || image.width > kMaxImageSide ||
      image.height > kMaxImageSide ||
      std::size_t{image.width} * std::size_t{image.height} > kMaxImagePixels) {
    throw UserError(path + ": the image is " + std::to_string(image.width) + " x " +
                    std::to_string(image.height) + " pixels (at most " +
                    std::to_string(kMaxImageSide) + " a side and " +
                    std::to_string(kMaxImagePixels) + " in all)");
  }
  MapImage img;
  img.width = static_cast<int>(image.width);
  img.height = static_cast<int>(image.height);
  const bool color = (image.format & PNG_FORMAT_FLAG_COLOR) != 0;
  const bool alpha = (image.format & PNG_FORMAT_FLAG_ALPHA) != 0;
  image.format = color ? (alpha ? PNG_FORMAT_RGBA : PNG_FORMAT_RGB)
                       : (alpha ? PNG_FORMAT_GA : PNG_FORMAT_GRAY);
  img.channels = static_cast<int>(PNG_IMAGE_PIXEL_CHANNELS(image.format));
  img.data.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, img.data.data(), 0, nullptr))
    throw UserError(path + ": bad PNG image: " + image.message);
  return img;
}

}  // namespace

MapImage parse_pgm(const std::string& bytes, const std::string& path_for_messages) {
  return PgmParser(bytes, path_for_messages).parse();
}

MapImage read_map_image(const std::string& path) {
  const std::string bytes = read_input_file(path, "map image");
  if (is_png(bytes)) return parse_png(bytes, path);
  if (bytes.size() >= 2 && bytes[0] == 'P' && (bytes[1] == '5' || bytes[1] == '2'))
    return parse_pgm(bytes, path);
  throw UserError(path + ": expected a PGM (P5 or P2) or PNG image");
}

}  // namespace couplet::scenario
