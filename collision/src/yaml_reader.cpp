#include "stance/collision/detail/yaml_reader.hpp"

#include <cmath>
#include <filesystem>
#include <set>
#include <system_error>

namespace stance::collision::detail {
namespace {

[[noreturn]] void syntaxError(const std::string& source, const YAML::ParserException& e) {
  std::ostringstream message;
  message << source << ':' << e.mark.line + 1 << ':' << e.mark.column + 1 << ": YAML syntax error: " << e.msg;
  throw std::runtime_error(message.str());
}

// A scalar converted by yaml-cpp, or an error naming what was expected.
template <typename T>
T scalarAs(const YamlReader& in, const YAML::Node& node, const std::string& element, const std::string& expected) {
  if (!node.IsScalar()) in.fail(node, element, expected);
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    in.fail(node, element, expected);
  }
}

}  // namespace

// yaml-cpp keeps both entries of a key written twice in one mapping and answers the
// first: deleting one "- name:" line of a list of maps merges two entries into one,
// silently. Every mapping is walked (with a stack of its own: no recursion) and a key
// met twice is an error. A second document ("---") would be dropped the same way.
YAML::Node YamlReader::checked(std::vector<YAML::Node> documents) const {
  if (documents.empty()) return YAML::Node();
  if (documents.size() > 1) fail(documents[1], "document 2", "one YAML document (a second '---' starts another)");
  std::vector<YAML::Node> stack{documents.front()};
  std::set<std::string> keys;
  while (!stack.empty()) {
    const YAML::Node node = stack.back();
    stack.pop_back();
    if (node.IsSequence()) {
      for (const YAML::Node& item : node) stack.push_back(item);
    } else if (node.IsMap()) {
      keys.clear();
      for (const auto& entry : node) {
        if (entry.first.IsScalar() && !keys.insert(entry.first.Scalar()).second) {
          fail(entry.first, "key '" + entry.first.Scalar() + "'", "each key once in its mapping (it is there already)");
        }
        stack.push_back(entry.second);
      }
    }
  }
  return documents.front();
}

YAML::Node YamlReader::loadFile(const std::string& path) const {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) throw std::runtime_error(path + ": expected a file, got a directory");
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAllFromFile(path);
  } catch (const YAML::BadFile&) {
    throw std::runtime_error(path + ": cannot open the file for reading");
  } catch (const YAML::ParserException& e) {
    syntaxError(path, e);
  } catch (const std::exception& e) {  // a read error of the stream (a device, a file gone)
    throw std::runtime_error(path + ": cannot read the file: " + e.what());
  }
  return checked(std::move(documents));
}

YAML::Node YamlReader::loadString(const std::string& text) const {
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(text);
  } catch (const YAML::ParserException& e) {
    syntaxError(source_, e);
  }
  return checked(std::move(documents));
}

double YamlReader::number(const YAML::Node& node, const std::string& element) const {
  const double value = scalarAs<double>(*this, node, element, "a number");
  // No quantity of a robot or a scenario comes near 1e9 (m, rad, kg, s, N); a larger
  // one is a slip of the keyboard that would end as infinities deep in a solve.
  if (!(std::abs(value) <= 1e9)) fail(node, element, "a finite number of magnitude at most 1e9");
  return value;
}

double YamlReader::positive(const YAML::Node& node, const std::string& element) const {
  const double value = number(node, element);
  if (!(value > 0.0)) fail(node, element, "a positive number");
  return value;
}

int YamlReader::integer(const YAML::Node& node, const std::string& element) const {
  return scalarAs<int>(*this, node, element, "an integer");
}

bool YamlReader::boolean(const YAML::Node& node, const std::string& element) const {
  return scalarAs<bool>(*this, node, element, "true or false");
}

std::string YamlReader::text(const YAML::Node& node, const std::string& element) const {
  if (!node.IsScalar()) fail(node, element, "a name");
  return node.as<std::string>();
}

Eigen::VectorXd YamlReader::numbers(const YAML::Node& node, const std::string& element, int size) const {
  if (!node.IsSequence() || (size > 0 && static_cast<int>(node.size()) != size)) {
    fail(node, element, size > 0 ? "a list of " + std::to_string(size) + " numbers" : "a list of numbers");
  }
  Eigen::VectorXd out(node.size());
  for (std::size_t i = 0; i < node.size(); ++i) {
    out[static_cast<Eigen::Index>(i)] = number(node[i], element + "[" + std::to_string(i) + "]");
  }
  return out;
}

}  // namespace stance::collision::detail
