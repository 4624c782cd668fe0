#include "io/yaml_reader.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

namespace dermadyn::io {
namespace {

int line_of_node(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? mark.line + 1 : 0;
}

std::optional<double> parse_number(const std::string& text) {
  double value = 0.0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (first != last && *first == '+') {
    ++first;
  }
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (ec != std::errc() || ptr != last || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

/// The line of a document start ('---') that follows content, 0 if none: YAML::Load reads the
/// first document only, and a second one would be ignored.
int second_document_line(const std::string& text) {
  std::istringstream lines(text);
  bool content = false;
  int number = 0;
  for (std::string line; std::getline(lines, line);) {
    ++number;
    const bool marker = line.rfind("---", 0) == 0 &&
                        (line.size() == 3 || std::isspace(static_cast<unsigned char>(line[3])));
    if (marker && content) {
      return number;
    }
    const auto first = line.find_first_not_of(" \t\r");
    if (!marker && first != std::string::npos && line[first] != '#' && line[first] != '%') {
      content = true;
    }
  }
  return 0;
}

} // namespace

std::string describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) {
    return "nothing";
  }
  if (node.IsSequence()) {
    return "a list";
  }
  if (node.IsMap()) {
    return "a map";
  }
  return fmt::format("'{}'", node.Scalar());
}

YamlFile::YamlFile(std::string path) : path_(std::move(path)) {
  std::ifstream in(path_, std::ios::binary);
  if (std::filesystem::is_directory(path_)) {
    throw InputError(path_, 0, "", "a readable YAML file", "a directory");
  }
  if (!std::filesystem::exists(path_)) {
    throw InputError(path_, 0, "", "a readable YAML file", "no such file");
  }
  if (!in) {
    throw InputError(path_, 0, "", "a readable YAML file", "a file that cannot be read");
  }
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  try {
    // YAML::Load, not LoadAll: yaml-cpp 0.7's LoadAll loops for ever, allocating, on a stray
    // ',' (jbeder/yaml-cpp#1040, fixed upstream after 0.7; found by fuzz/fuzz_material).
    root_ = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(path_, e.mark.line + 1, "", "well-formed YAML", e.msg);
  }
  if (const int second = second_document_line(text); second > 0) {
    throw InputError(path_, second, "", "one YAML document", "a second '---' document");
  }
  if (!root_.IsMap()) {
    throw InputError(path_, line_of_node(root_), "", "a mapping of keys to values",
                     describe(root_));
  }
  refuse_duplicate_keys(root_, "");
}

void YamlFile::refuse_duplicate_keys(const YAML::Node& node, const std::string& path) const {
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      refuse_duplicate_keys(node[i], fmt::format("{}[{}]", path, i));
    }
    return;
  }
  if (!node.IsMap()) {
    return;
  }
  // yaml-cpp keeps both entries of a repeated key and finds the first: refuse instead, as a
  // second value that is never read (nor checked) is a silent wrong result.
  std::map<std::string, int> first_line;
  for (const auto& entry : node) {
    const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : describe(entry.first);
    const std::string dotted = path.empty() ? key : path + "." + key;
    const int line = line_of_node(entry.first);
    if (const auto [it, fresh] = first_line.emplace(key, line); !fresh) {
      throw InputError(path_, line, dotted, "each key once in its map",
                       fmt::format("'{}' again (first at line {})", key, it->second));
    }
    refuse_duplicate_keys(entry.second, dotted);
  }
}

YamlMap YamlFile::root() const {
  return YamlMap(*this, root_, "", 1);
}

int YamlFile::line_of(std::string_view dotted_key) const {
  YAML::Node at = root_;
  int line = line_of_node(root_);
  std::size_t start = 0;
  while (start <= dotted_key.size()) {
    const std::size_t dot = std::min(dotted_key.find('.', start), dotted_key.size());
    std::string part(dotted_key.substr(start, dot - start));
    int index = -1;
    if (const std::size_t bracket = part.find('['); bracket != std::string::npos) {
      index = std::atoi(part.c_str() + bracket + 1);
      part.resize(bracket);
    }
    if (!at.IsMap()) {
      return line;
    }
    // The key's own line: an empty value's node is marked at the next token, a line below.
    bool found = false;
    for (const auto& entry : at) {
      if (entry.first.IsScalar() && entry.first.Scalar() == part) {
        line = line_of_node(entry.first);
        at = entry.second;
        found = true;
        break;
      }
    }
    if (!found) {
      return line;
    }
    if (index >= 0 && at.IsSequence() && index < static_cast<int>(at.size())) {
      at = at[static_cast<std::size_t>(index)];
      line = line_of_node(at);
    }
    start = dot + 1;
  }
  return line;
}

void YamlFile::fail(const YAML::Node& at, const std::string& key, const std::string& expected,
                    const std::string& found) const {
  // An empty value's node is marked at the next token: the key's line instead.
  const bool empty = !at.IsDefined() || at.IsNull();
  throw InputError(path_, empty && !key.empty() ? line_of(key) : line_of_node(at), key, expected,
                   found);
}

void YamlFile::fail(int line, const std::string& key, const std::string& expected,
                    const std::string& found) const {
  throw InputError(path_, line, key, expected, found);
}

YamlMap::YamlMap(const YamlFile& file, YAML::Node node, std::string path, int line)
    : file_(&file), node_(std::move(node)), path_(std::move(path)), line_(line) {}

std::string YamlMap::key_path(std::string_view key) const {
  return path_.empty() ? std::string(key) : fmt::format("{}.{}", path_, key);
}

bool YamlMap::has(std::string_view key) const {
  return bool(node_[std::string(key)]);
}

YAML::Node YamlMap::required(std::string_view key) const {
  const YAML::Node value = node_[std::string(key)];
  if (!value) {
    file_->fail(line_, key_path(key), "this key to be present", "it missing");
  }
  return value;
}

double YamlMap::number(std::string_view key) const {
  const YAML::Node value = required(key);
  const auto parsed = value.IsScalar() ? parse_number(value.Scalar()) : std::nullopt;
  if (!parsed) {
    file_->fail(value, key_path(key), "a finite number", describe(value));
  }
  return *parsed;
}

std::vector<double> YamlMap::numbers(std::string_view key) const {
  const YAML::Node value = required(key);
  if (!value.IsSequence()) {
    file_->fail(value, key_path(key), "a list of numbers such as [0.4, 1.2]", describe(value));
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const YAML::Node item = value[i];
    const auto parsed = item.IsScalar() ? parse_number(item.Scalar()) : std::nullopt;
    if (!parsed) {
      file_->fail(item, fmt::format("{}[{}]", key_path(key), i), "a finite number", describe(item));
    }
    out.push_back(*parsed);
  }
  return out;
}

bool YamlMap::boolean(std::string_view key) const {
  const YAML::Node value = required(key);
  if (value.IsScalar()) {
    const std::string& s = value.Scalar();
    if (s == "true" || s == "false") {
      return s == "true";
    }
  }
  file_->fail(value, key_path(key), "true or false", describe(value));
}

std::string YamlMap::text(std::string_view key) const {
  const YAML::Node value = required(key);
  if (!value.IsScalar()) {
    file_->fail(value, key_path(key), "a text value", describe(value));
  }
  return value.Scalar();
}

YamlMap YamlMap::map(std::string_view key) const {
  const YAML::Node value = required(key);
  if (!value.IsMap()) {
    file_->fail(value, key_path(key), "a map of keys to values", describe(value));
  }
  int key_line = line_;
  for (const auto& entry : node_) {
    if (entry.first.Scalar() == key) {
      key_line = line_of_node(entry.first);
    }
  }
  return YamlMap(*file_, value, key_path(key), key_line);
}

void YamlMap::allow_only(std::initializer_list<std::string_view> allowed) const {
  for (const auto& entry : node_) {
    const std::string key = entry.first.Scalar();
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      file_->fail(entry.first, key_path(key),
                  fmt::format("one of the keys {}", fmt::join(allowed, ", ")),
                  fmt::format("unknown key '{}'", key));
    }
  }
}

void YamlMap::fail(std::string_view key, const std::string& expected,
                   const std::string& found) const {
  const std::string path = key_path(key);
  file_->fail(file_->line_of(path), path, expected, found);
}

} // namespace dermadyn::io
