// Reading the YAML map files (ROS map_server maps, Open-RMF nav graphs) through yaml-cpp, with
// every problem a UserError "file:line:column: what was expected".
#pragma once

#include <initializer_list>
#include <string>

#include <yaml-cpp/yaml.h>

namespace couplet::scenario {

class YamlFile {
 public:
  // Parses `text`; `path` names the file in messages.
  YamlFile(const std::string& text, std::string path);

  [[nodiscard]] const YAML::Node& root() const { return root_; }
  [[nodiscard]] const std::string& path() const { return path_; }

  [[noreturn]] void fail(const YAML::Node& at, const std::string& what) const;

  // A mapping whose keys are all in `required` or `optional`, with every required key present.
  void mapping(const YAML::Node& v, const std::string& what,
               std::initializer_list<const char*> required,
               std::initializer_list<const char*> optional) const;
  [[nodiscard]] std::string string(const YAML::Node& v, const std::string& key) const;
  [[nodiscard]] double number(const YAML::Node& v, const std::string& key) const;
  [[nodiscard]] bool flag(const YAML::Node& v, const std::string& key) const;  // true/false, 1/0

 private:
  std::string path_;
  YAML::Node root_;
};

// Whether `text` is a YAML mapping with top-level `key`. Throws UserError on bad YAML.
[[nodiscard]] bool yaml_has_top_key(const std::string& text, const std::string& path,
                                    const char* key);

// "file:line:column" of a node, for messages.
[[nodiscard]] std::string yaml_where(const std::string& path, const YAML::Node& at);

// A scalar as a message shows it: quoted, cut at 40 characters; non-scalars by their kind.
[[nodiscard]] std::string describe_yaml(const YAML::Node& v);

}  // namespace couplet::scenario
