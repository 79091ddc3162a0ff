#pragma once
// Strict reading of YAML files. A YamlView is a node plus where it came from; every accessor checks the
// type and every map is checked for unknown keys, so a typo is an error with file:line:col, never a
// silently ignored setting.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace plga {

/// The largest YAML file read: a scenario or experiment is a few kilobytes.
inline constexpr std::uintmax_t kMaxYamlBytes = std::uintmax_t(1) << 20;

class YamlView {
 public:
  /// Parse a file; a missing file, one that is not a regular file of at most kMaxYamlBytes, text that is not
  /// UTF-8 or a syntax error is a UserError naming the file (and line for the last two).
  static YamlView load_file(const std::filesystem::path& file);
  static YamlView load_string(const std::string& text, const std::string& name);

  YamlView(YAML::Node node, std::string file, std::string path);

  /// "file:line:col" of this node (1-based).
  std::string where() const;
  /// A UserError "file:line:col: field 'path': message".
  [[noreturn]] void fail(const std::string& message) const;

  bool is_sequence() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }
  bool has(const std::string& key) const;
  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }

  /// Fail unless this is a map whose keys are all in `allowed`; suggests the closest allowed key.
  void expect_keys(const std::vector<std::string>& allowed) const;
  void expect_map() const;
  void expect_sequence() const;

  YamlView operator[](const std::string& key) const;  ///< required key
  std::optional<YamlView> get(const std::string& key) const;
  std::vector<YamlView> items() const;                            ///< elements of a sequence
  std::vector<std::pair<std::string, YamlView>> entries() const;  ///< key/value pairs of a map, in file order

  std::string as_string() const;
  double as_double() const;
  int as_int() const;
  bool as_bool() const;
  std::vector<double> as_doubles(std::size_t expected_size = 0) const;
  /// A scalar string or a sequence of strings, always as a list.
  std::vector<std::string> as_strings() const;
  /// A name that becomes part of file names and item IDs: 1 to kMaxNameLength letters, digits, '-' or '_',
  /// starting with a letter or digit (no '.', which separates the parts of an item ID, no '/').
  std::string as_name() const;
  static constexpr std::size_t kMaxNameLength = 64;
  /// The rule as_name checks, for names that are not a node's value (a map's keys).
  static bool is_name(const std::string& text);
  /// A scalar string that must be one of `allowed`.
  std::string as_choice(const std::vector<std::string>& allowed) const;

 private:
  std::string child_path(const std::string& key) const;
  /// The keys of a map in file order; a non-text or repeated key fails with both places.
  std::vector<std::pair<std::string, YAML::Node>> unique_entries() const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
};

}  // namespace plga
