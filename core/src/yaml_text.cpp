#include "granary/core/yaml_text.hpp"

#include <map>

#include "granary/core/config_error.hpp"

namespace granary::core {
namespace {

int line_of(const YAML::Mark& mark) { return mark.line >= 0 ? mark.line + 1 : 0; }

// Deeper documents are refused rather than walked: the walk is recursive and its input untrusted.
constexpr int kMaxDepth = 200;

std::string joined(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

void reject_duplicate_keys(const YAML::Node& node, const std::string& path, int depth, const std::string& source) {
  if (depth > kMaxDepth) {
    throw ConfigError(source, line_of(node.Mark()), path,
                      "nested deeper than " + std::to_string(kMaxDepth) + " levels");
  }
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      reject_duplicate_keys(node[i], path + "[" + std::to_string(i) + "]", depth + 1, source);
    }
    return;
  }
  if (!node.IsMap()) return;
  std::map<std::string, int> first_line;
  for (const auto& kv : node) {
    if (!kv.first.IsScalar()) continue;  // granary reads no non-scalar keys; their own readers reject them
    const std::string key = kv.first.Scalar();
    const int line = line_of(kv.first.Mark());
    const auto [at, inserted] = first_line.emplace(key, line);
    if (!inserted) {
      throw ConfigError(source, line, joined(path, key),
                        "key written twice (first at line " + std::to_string(at->second) + "); keep one");
    }
    reject_duplicate_keys(kv.second, joined(path, key), depth + 1, source);
  }
}

}  // namespace

YAML::Node parse_yaml(const std::string& text, const std::string& source_name) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source_name, line_of(e.mark), "", "invalid YAML: " + e.msg);
  }
  reject_duplicate_keys(root, "", 0, source_name);
  return root;
}

}  // namespace granary::core
