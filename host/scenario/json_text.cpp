#include "host/scenario/json_text.h"

#include <algorithm>
#include <utility>
#include <vector>

#include "host/scenario/input_file.h"
#include "host/util/error.h"

namespace couplet::scenario {

namespace {

using json = nlohmann::json;

[[noreturn]] void fail_at(const std::string& file, const std::string& text, std::size_t offset,
                          const std::string& what) {
  const TextPosition p = position_of(text, offset);
  throw UserError(file + ":" + std::to_string(p.line) + ":" + std::to_string(p.column) + ": " +
                  what);
}

// nlohmann's DOM parser recurses in places (copies, dumps) and so would our readers: bound the
// depth first, outside strings, where a bracket means structure.
void check_depth(const std::string& text, const std::string& file) {
  std::size_t depth = 0;
  bool in_string = false;
  bool escaped = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (escaped) {
        escaped = false;
      } else if (c == '\\') {
        escaped = true;
      } else if (c == '"') {
        in_string = false;
      }
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) {
        fail_at(file, text, i,
                "JSON nested deeper than " + std::to_string(kMaxJsonDepth) +
                    " levels (a scenario needs far fewer)");
      }
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
}

// The description part of an nlohmann message, without its "[json.exception…] parse error at
// line L, column C: " prefix (we print our own position).
std::string describe(const std::string& what) {
  std::string s = what;
  if (const auto p = s.find("] "); s.rfind("[json.exception", 0) == 0 && p != std::string::npos) {
    s = s.substr(p + 2);
  }
  if (s.rfind("parse error", 0) == 0) {
    if (const auto p = s.find(": "); p != std::string::npos) s = s.substr(p + 2);
  }
  return s;
}

// Builds the DOM like nlohmann's own SAX DOM parser, but refuses duplicate keys (which nlohmann
// would silently overwrite) and keeps the error position for every kind of parse error.
class Builder final : public nlohmann::json_sax<json> {
 public:
  json root;
  std::string duplicate_pointer;  // set when a key repeats
  std::string duplicate_key;
  bool failed = false;
  bool too_many_values = false;
  std::size_t error_position = 0;  // bytes read, the offending one included
  std::string error_token;         // the token being read, as nlohmann renders it
  std::string error_message;

  bool null() override { return place(json(nullptr)); }
  bool boolean(bool v) override { return place(json(v)); }
  bool number_integer(number_integer_t v) override { return place(json(v)); }
  bool number_unsigned(number_unsigned_t v) override { return place(json(v)); }
  bool number_float(number_float_t v, const string_t&) override { return place(json(v)); }
  bool string(string_t& v) override { return place(json(std::move(v))); }
  bool binary(binary_t& v) override { return place(json(std::move(v))); }

  bool start_object(std::size_t) override {
    if (!count_value()) return false;
    json* node = insert(json::object());
    frames_.push_back({node, {}, 0});
    return true;
  }
  bool key(string_t& k) override {
    Frame& f = frames_.back();
    if (f.node->contains(k)) {
      duplicate_pointer = json_child(pointer_to_top(), k);
      duplicate_key = k;
      return false;
    }
    f.key = std::move(k);
    return true;
  }
  bool end_object() override {
    frames_.pop_back();
    return true;
  }
  bool start_array(std::size_t) override {
    if (!count_value()) return false;
    json* node = insert(json::array());
    frames_.push_back({node, {}, 0});
    return true;
  }
  bool end_array() override {
    frames_.pop_back();
    return true;
  }
  bool parse_error(std::size_t position, const std::string& last_token,
                   const nlohmann::detail::exception& ex) override {
    failed = true;
    error_position = position;
    error_token = last_token;
    error_message = describe(ex.what());
    return false;
  }

 private:
  struct Frame {
    json* node;
    std::string key;        // objects: the key being read
    std::size_t count = 0;  // arrays: elements so far
  };

  bool place(json&& v) {
    if (!count_value()) return false;
    insert(std::move(v));
    return true;
  }

  // Every value costs memory well beyond its bytes in the text (a `{}` is a heap-allocated map).
  bool count_value() {
    if (++values_ <= kMaxJsonValues) return true;
    too_many_values = true;
    return false;
  }

  // The parent's storage does not move while a child is open, so the pointer stays valid until
  // the child's frame is popped (the same argument as nlohmann's json_sax_dom_parser).
  json* insert(json&& v) {
    if (frames_.empty()) {
      root = std::move(v);
      return &root;
    }
    Frame& f = frames_.back();
    if (f.node->is_array()) {
      f.node->push_back(std::move(v));
      ++f.count;
      return &f.node->back();
    }
    json& slot = (*f.node)[f.key];
    slot = std::move(v);
    return &slot;
  }

  std::string pointer_to_top() const {
    std::string p;
    for (std::size_t i = 0; i + 1 < frames_.size(); ++i) {
      const Frame& f = frames_[i];
      p = f.node->is_array() ? json_child(p, f.count - 1) : json_child(p, f.key);
    }
    return p;
  }

  std::vector<Frame> frames_;
  std::size_t values_ = 0;
};

}  // namespace

std::string json_child(const std::string& pointer, std::string_view key) {
  std::string out = pointer;
  out += '/';
  for (char c : key) {
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else {
      out += c;
    }
  }
  return out;
}

std::string json_child(const std::string& pointer, std::size_t index) {
  return pointer + "/" + std::to_string(index);
}

json parse_json_text(const std::string& text, const std::string& path_for_messages) {
  check_depth(text, path_for_messages);
  Builder builder;
  const bool ok = json::sax_parse(text, &builder, json::input_format_t::json, true, false);
  if (!builder.duplicate_pointer.empty()) {
    throw UserError(path_for_messages + ": " + builder.duplicate_pointer + ": duplicate key '" +
                    builder.duplicate_key + "' (each key may appear once)");
  }
  if (builder.too_many_values) {
    throw UserError(path_for_messages + ": the JSON holds more than " +
                    std::to_string(kMaxJsonValues) + " values (the limit for a config file)");
  }
  if (builder.failed || !ok) {
    // nlohmann reports the count of bytes read, so the offending byte is the one before. A number
    // too large is only known once read whole: point at its first digit. (The token string is
    // not used otherwise, as it can include earlier tokens.)
    const std::size_t read = std::min(builder.error_position, text.size());
    const std::string& token = builder.error_token;
    std::size_t offset = read > 0 ? read - 1 : 0;
    if (builder.error_message.rfind("number overflow", 0) == 0 && token.size() <= read &&
        text.compare(read - token.size(), token.size(), token) == 0) {
      offset = read - token.size();
    }
    fail_at(path_for_messages, text, offset, "JSON syntax error: " + builder.error_message);
  }
  return std::move(builder.root);
}

}  // namespace couplet::scenario
