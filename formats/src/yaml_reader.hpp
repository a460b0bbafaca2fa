#pragma once
// Typed access to YAML nodes with errors that name the file, line and column,
// the element and what was expected: the one yaml-cpp wrapper, private to the file
// readers (robot sidecars and scenarios).
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace stance::formats::detail {

class YamlReader {
 public:
  explicit YamlReader(std::string source) : source_(std::move(source)) {}

  // Parses a file (or text read from source()); a syntax error, a key written twice
  // in one mapping or a second document becomes a runtime_error with its position.
  YAML::Node loadFile(const std::string& path) const;
  YAML::Node loadString(const std::string& text) const;

  [[noreturn]] void fail(const YAML::Node& node, const std::string& element, const std::string& expected) const {
    std::ostringstream message;
    message << source_;
    if (node.IsDefined() && node.Mark().line >= 0) {
      message << ':' << node.Mark().line + 1 << ':' << node.Mark().column + 1;
    }
    message << ": " << element << ": expected " << expected;
    throw std::runtime_error(message.str());
  }

  YAML::Node child(const YAML::Node& parent, const std::string& key, const std::string& element) const {
    if (!parent.IsMap()) fail(parent, element, "a map");
    const YAML::Node node = parent[key];
    if (!node) fail(parent, element, "a key '" + key + "'");
    return node;
  }

  double number(const YAML::Node& node, const std::string& element) const;
  double positive(const YAML::Node& node, const std::string& element) const;
  int integer(const YAML::Node& node, const std::string& element) const;
  bool boolean(const YAML::Node& node, const std::string& element) const;
  std::string text(const YAML::Node& node, const std::string& element) const;
  // A list of exactly `size` numbers (size > 0) or of any length (size == 0).
  Eigen::VectorXd numbers(const YAML::Node& node, const std::string& element, int size = 0) const;
  Eigen::Vector3d vector3(const YAML::Node& node, const std::string& element) const {
    return numbers(node, element, 3);
  }

  const std::string& source() const { return source_; }

 private:
  // The one document of `text` (named `source` in errors), its mappings' keys checked.
  YAML::Node parsed(const std::string& text, const std::string& source) const;

  std::string source_;
};

}  // namespace stance::formats::detail
