#include "host/scenario/yaml_text.h"

#include <cmath>

#include "host/scenario/key_set.h"
#include "host/util/error.h"

namespace couplet::scenario {

std::string describe_yaml(const YAML::Node& v) {
  switch (v.Type()) {
    case YAML::NodeType::Null:
      return "nothing";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Scalar: {
      std::string s = v.Scalar();
      if (s.size() > 40) s = s.substr(0, 40) + "...";
      for (char& c : s)
        if (static_cast<unsigned char>(c) < 0x20) c = '?';
      return "'" + s + "'";
    }
    default:
      return "an undefined value";
  }
}

YamlFile::YamlFile(const std::string& text, std::string path) : path_(std::move(path)) {
  try {
    root_ = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw UserError(path_ + ":" + std::to_string(e.mark.line + 1) + ":" +
                    std::to_string(e.mark.column + 1) + ": YAML syntax error: " + e.msg);
  }
}

bool yaml_has_top_key(const std::string& text, const std::string& path, const char* key) {
  const YamlFile f(text, path);
  return f.root().IsMap() && f.root()[key];
}

std::string yaml_where(const std::string& path, const YAML::Node& at) {
  const YAML::Mark m = at.IsDefined() ? at.Mark() : YAML::Mark::null_mark();
  if (m.is_null()) return path;
  return path + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

void YamlFile::fail(const YAML::Node& at, const std::string& what) const {
  throw UserError(yaml_where(path_, at) + ": " + what);
}

void YamlFile::mapping(const YAML::Node& v, const std::string& what,
                       std::initializer_list<const char*> required,
                       std::initializer_list<const char*> optional) const {
  if (!v.IsMap()) fail(v, "expected " + what + " (a mapping), got " + describe_yaml(v));
  const KeySet keys{required, optional};
  for (const auto& kv : v) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string();
    if (!keys.has(key)) {
      fail(kv.first, "unknown key " + describe_yaml(kv.first) + " in " + what +
                         " (expected one of: " + keys.listed() + ")");
    }
  }
  for (const char* k : required) {
    if (!v[k]) fail(v, "missing required key '" + std::string(k) + "' in " + what);
  }
}

std::string YamlFile::string(const YAML::Node& v, const std::string& key) const {
  if (!v.IsScalar()) fail(v, "expected a string for '" + key + "', got " + describe_yaml(v));
  return v.Scalar();
}

double YamlFile::number(const YAML::Node& v, const std::string& key) const {
  double d = 0.0;
  if (!v.IsScalar() || !YAML::convert<double>::decode(v, d) || !std::isfinite(d))
    fail(v, "expected a number for '" + key + "', got " + describe_yaml(v));
  return d;
}

bool YamlFile::flag(const YAML::Node& v, const std::string& key) const {
  if (v.IsScalar() && (v.Scalar() == "0" || v.Scalar() == "1")) return v.Scalar() == "1";
  bool b = false;
  if (!v.IsScalar() || !YAML::convert<bool>::decode(v, b))
    fail(v, "expected true or false (or 1 or 0) for '" + key + "', got " + describe_yaml(v));
  return b;
}

}  // namespace couplet::scenario
