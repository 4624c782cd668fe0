#pragma once
/// @file yaml_reader.hpp
/// Checked reading of YAML input files (yaml-cpp underneath): every failure is an InputError
/// with file, line, dotted key, expected and found. Unknown keys are refused, never ignored.

#include "io/input_error.hpp"

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>
#include <yaml-cpp/yaml.h>

namespace dermadyn::io {

class YamlFile;

/// A mapping node of a file, addressed by its dotted key path ("" for the root).
class YamlMap {
public:
  /// `line` is where the map's key stands (1 for the root), for messages about missing keys.
  YamlMap(const YamlFile& file, YAML::Node node, std::string path, int line);

  [[nodiscard]] bool has(std::string_view key) const;
  [[nodiscard]] double number(std::string_view key) const;
  [[nodiscard]] std::vector<double> numbers(std::string_view key) const;
  [[nodiscard]] bool boolean(std::string_view key) const;
  [[nodiscard]] std::string text(std::string_view key) const;
  [[nodiscard]] YamlMap map(std::string_view key) const;
  /// Refuses any key not in `allowed`.
  void allow_only(std::initializer_list<std::string_view> allowed) const;
  [[nodiscard]] std::string key_path(std::string_view key) const;
  /// Throws InputError at the key's line.
  [[noreturn]] void fail(std::string_view key, const std::string& expected,
                         const std::string& found) const;

private:
  [[nodiscard]] YAML::Node required(std::string_view key) const;

  const YamlFile* file_; // not owned; the file outlives its maps
  YAML::Node node_;
  std::string path_;
  int line_;
};

/// A parsed YAML file. Throws InputError for a missing, unreadable or directory path, malformed
/// YAML (with the line the parser stopped at), more than one document, a document that is not a
/// mapping, or a key repeated in any of its maps (with both lines).
class YamlFile {
public:
  explicit YamlFile(std::string path);

  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] YamlMap root() const;
  /// The parsed document itself (a mapping).
  [[nodiscard]] const YAML::Node& document() const { return root_; }
  /// 1-based line of the node at a dotted key path such as "ogden.mu_MPa[1]" (the nearest
  /// existing ancestor when the key is absent).
  [[nodiscard]] int line_of(std::string_view dotted_key) const;
  [[noreturn]] void fail(const YAML::Node& at, const std::string& key, const std::string& expected,
                         const std::string& found) const;
  [[noreturn]] void fail(int line, const std::string& key, const std::string& expected,
                         const std::string& found) const;

private:
  /// Throws InputError at the second occurrence of a key in any map under `node`.
  void refuse_duplicate_keys(const YAML::Node& node, const std::string& path) const;

  std::string path_;
  YAML::Node root_;
};

/// How a node shows in an error message: its scalar text, or "a list" / "a map" / "nothing".
[[nodiscard]] std::string describe(const YAML::Node& node);

} // namespace dermadyn::io
