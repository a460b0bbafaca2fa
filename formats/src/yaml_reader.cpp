#include "yaml_reader.hpp"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <system_error>

namespace stance::formats::detail {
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

namespace {

// An alias that would make the document a cycle, or expand it past kMaxExpandedNodes.
struct AliasError {
  YAML::Mark mark;
  std::string message;
};

// Lists, maps and scalars a document may hold once its aliases are expanded: a
// robot or scenario holds a few thousand; a handful of nested aliases can otherwise
// make billions of nodes out of a few lines, for every reader that walks them.
constexpr std::size_t kMaxExpandedNodes = 100000;

// Walks a stream's documents without building them: whether one after the first has
// content, and where it starts (YAML::LoadAll cannot serve: yaml-cpp 0.7 loops
// forever on a stray ',' at the top level, handing out empty documents without
// consuming it, jbeder/yaml-cpp#1040; the walk stops at the first empty one after the
// first, as the upstream fix does). It also sizes each anchored node with its aliases
// expanded: an alias to a node still open (inside itself, which yaml-cpp accepts and
// makes a cyclic graph of) and a document past kMaxExpandedNodes are AliasErrors.
class DocumentProbe : public YAML::EventHandler {
 public:
  bool content = false;
  YAML::Mark start;
  void OnDocumentStart(const YAML::Mark& mark) override {
    content = false;
    start = mark;
    open_.clear();
    sizes_.clear();
    total_ = 0;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override { leaf(mark, anchor, 1); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    content = true;
    const auto found = sizes_.find(anchor);
    if (found == sizes_.end()) throw AliasError{mark, "an alias to a node defined before it, got one to a node it is inside (a cycle)"};
    leaf(mark, YAML::NullAnchor, found->second);
  }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, const std::string&) override {
    content = true;
    leaf(mark, anchor, 1);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    content = true;
    open_.push_back({anchor, 1, mark});
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, YAML::EmitterStyle::value) override {
    content = true;
    open_.push_back({anchor, 1, mark});
  }
  void OnMapEnd() override { close(); }

 private:
  struct Open {
    YAML::anchor_t anchor;
    std::size_t size;  // nodes below it so far, itself included, aliases expanded
    YAML::Mark mark;
  };
  void leaf(const YAML::Mark& mark, YAML::anchor_t anchor, std::size_t size) {
    if (anchor != YAML::NullAnchor) sizes_[anchor] = size;
    add(mark, size);
  }
  void add(const YAML::Mark& mark, std::size_t size) {
    total_ += size;
    if (total_ > kMaxExpandedNodes || size > kMaxExpandedNodes) {
      throw AliasError{mark, "aliases that keep the document under " + std::to_string(kMaxExpandedNodes) + " nodes"};
    }
    if (!open_.empty()) open_.back().size += size;
  }
  void close() {
    if (open_.empty()) return;
    const Open done = open_.back();
    open_.pop_back();
    if (done.anchor != YAML::NullAnchor) sizes_[done.anchor] = done.size;
    if (!open_.empty()) open_.back().size += done.size;  // counted in total_ as its parts came
  }
  std::vector<Open> open_;
  std::map<YAML::anchor_t, std::size_t> sizes_;
  std::size_t total_ = 0;  // nodes of the document, aliases expanded
};

}  // namespace

// yaml-cpp keeps both entries of a key written twice in one mapping and answers the
// first: deleting one "- name:" line of a list of maps merges two entries into one,
// silently. Every mapping is walked (with a stack of its own: no recursion) and a key
// met twice is an error. A second document ("---") would be dropped the same way.
YAML::Node YamlReader::parsed(const std::string& text, const std::string& source) const {
  YAML::Node root;
  try {
    std::istringstream stream(text);
    YAML::Parser parser(stream);
    DocumentProbe probe;
    for (int document = 0; parser.HandleNextDocument(probe); ++document) {
      if (document == 0) continue;
      if (!probe.content) break;
      std::ostringstream message;
      message << source << ':' << probe.start.line + 1 << ':' << probe.start.column + 1
              << ": document 2: expected one YAML document (a second '---' starts another)";
      throw std::runtime_error(message.str());
    }
    root = YAML::Load(text);
  } catch (const AliasError& e) {
    std::ostringstream message;
    message << source << ':' << e.mark.line + 1 << ':' << e.mark.column + 1 << ": YAML alias: expected " << e.message;
    throw std::runtime_error(message.str());
  } catch (const YAML::DeepRecursion& e) {
    // yaml-cpp's parser recurses once per level and guards its depth (it stops near
    // 500 levels, far below a stack's end); its own message is "bad file".
    std::ostringstream message;
    message << source << ':' << e.mark.line + 1 << ':' << e.mark.column + 1
            << ": YAML nesting too deep: expected lists and maps nested fewer than 500 levels deep";
    throw std::runtime_error(message.str());
  } catch (const YAML::ParserException& e) {
    syntaxError(source, e);
  }
  std::vector<YAML::Node> stack{root};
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
  return root;
}

YAML::Node YamlReader::loadFile(const std::string& path) const {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) throw std::runtime_error(path + ": expected a file, got a directory");
  std::ifstream file(path, std::ios::binary);
  if (!file) throw std::runtime_error(path + ": cannot open the file for reading");
  std::ostringstream text;
  text << file.rdbuf();
  if (file.bad()) throw std::runtime_error(path + ": cannot read the file");
  return parsed(text.str(), path);
}

YAML::Node YamlReader::loadString(const std::string& text) const { return parsed(text, source_); }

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

}  // namespace stance::formats::detail
