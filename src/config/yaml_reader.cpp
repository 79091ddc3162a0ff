#include "config/yaml_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>

#include "core/io.hpp"

namespace plga {

YamlView::YamlView(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

YamlView YamlView::load_string(const std::string& text, const std::string& name) {
  if (const std::size_t bad = first_invalid_utf8(text); bad != std::string::npos) {
    char byte[8];
    std::snprintf(byte, sizeof byte, "0x%02X", static_cast<unsigned char>(text[bad]));
    throw UserError(name + ":" + line_column(text, bad) + ": byte " + byte +
                    " is not UTF-8; YAML files must be UTF-8 text");
  }
  try {
    YAML::Node root = YAML::Load(text);
    if (!root.IsDefined() || root.IsNull()) throw UserError(name + ": the file is empty");
    return YamlView(root, name, "");
  } catch (const YAML::ParserException& e) {
    throw UserError(name + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                    ": malformed YAML: " + e.msg);
  }
}

YamlView YamlView::load_file(const std::filesystem::path& file) {
  return load_string(read_text_file(file, "YAML file", kMaxYamlBytes), file.string());
}

std::string YamlView::where() const {
  const YAML::Mark mark = node_.Mark();
  if (mark.line < 0) return file_;
  return file_ + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

void YamlView::fail(const std::string& message) const {
  const std::string field = path_.empty() ? std::string() : "field '" + path_ + "': ";
  throw UserError(where() + ": " + field + message);
}

bool YamlView::has(const std::string& key) const { return node_.IsMap() && node_[key].IsDefined(); }

void YamlView::expect_map() const {
  if (!node_.IsMap()) fail("expected a map of key: value entries");
}

void YamlView::expect_sequence() const {
  if (!node_.IsSequence()) fail("expected a list");
}

std::string YamlView::child_path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

std::vector<std::pair<std::string, YAML::Node>> YamlView::unique_entries() const {
  expect_map();
  std::vector<std::pair<std::string, YAML::Node>> out;
  std::map<std::string, std::string> seen;  // key -> where it was first given
  for (const auto& entry : node_) {
    if (!entry.first.IsScalar()) YamlView(entry.first, file_, path_).fail("a key must be plain text");
    const std::string key = entry.first.as<std::string>();
    const YamlView here(entry.first, file_, child_path(key));
    if (const auto [it, fresh] = seen.emplace(key, here.where()); !fresh)
      here.fail("key '" + key + "' is given twice (first at " + it->second + ")");
    out.emplace_back(key, entry.first);
  }
  return out;
}

void YamlView::expect_keys(const std::vector<std::string>& allowed) const {
  for (const auto& [key, key_node] : unique_entries()) {
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    YamlView(key_node, file_, child_path(key))
        .fail("unknown key '" + key + "'" + did_you_mean(closest_match(key, allowed)) +
              "; allowed: " + join_allowed(allowed));
  }
}

YamlView YamlView::operator[](const std::string& key) const {
  auto child = get(key);
  if (!child) {
    expect_map();
    fail("missing required key '" + key + "'");
  }
  return *child;
}

std::optional<YamlView> YamlView::get(const std::string& key) const {
  if (!node_.IsMap()) return std::nullopt;
  YAML::Node child = node_[key];
  if (!child.IsDefined()) return std::nullopt;
  return YamlView(child, file_, child_path(key));
}

std::vector<YamlView> YamlView::items() const {
  expect_sequence();
  std::vector<YamlView> out;
  std::size_t i = 0;
  for (const auto& child : node_) out.emplace_back(child, file_, path_ + "[" + std::to_string(i++) + "]");
  return out;
}

std::vector<std::pair<std::string, YamlView>> YamlView::entries() const {
  std::vector<std::pair<std::string, YamlView>> out;
  for (const auto& [key, key_node] : unique_entries())
    out.emplace_back(key, YamlView(node_[key], file_, child_path(key)));
  return out;
}

std::string YamlView::as_string() const {
  if (!node_.IsScalar()) fail("expected a text value");
  return node_.as<std::string>();
}

bool YamlView::is_name(const std::string& name) {
  return !name.empty() && name.size() <= kMaxNameLength && std::isalnum(static_cast<unsigned char>(name[0])) &&
         std::all_of(name.begin(), name.end(),
                     [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_'; });
}

std::string YamlView::as_name() const {
  const std::string name = as_string();
  if (!is_name(name))
    fail("'" + (name.size() > kMaxNameLength ? name.substr(0, kMaxNameLength) + "..." : name) +
         "' is no name: it names files, "
         "so it must be 1 to " +
         std::to_string(kMaxNameLength) + " letters, digits, '-' or '_', starting with a letter or digit");
  return name;
}

double YamlView::as_double() const {
  if (!node_.IsScalar()) fail("expected a number");
  try {
    const double v = node_.as<double>();
    if (!std::isfinite(v)) fail("expected a finite number, got '" + node_.Scalar() + "'");
    return v;
  } catch (const YAML::BadConversion&) {
    fail("expected a number, got '" + node_.Scalar() + "'");
  }
}

int YamlView::as_int() const {
  if (!node_.IsScalar()) fail("expected an integer");
  try {
    return node_.as<int>();
  } catch (const YAML::BadConversion&) {
    fail("expected an integer, got '" + node_.Scalar() + "'");
  }
}

bool YamlView::as_bool() const {
  if (!node_.IsScalar()) fail("expected true or false");
  try {
    return node_.as<bool>();
  } catch (const YAML::BadConversion&) {
    fail("expected true or false, got '" + node_.Scalar() + "'");
  }
}

std::vector<double> YamlView::as_doubles(std::size_t expected_size) const {
  std::vector<double> out;
  if (!node_.IsSequence()) fail("expected a list of numbers");
  for (const auto& item : items()) out.push_back(item.as_double());
  if (expected_size && out.size() != expected_size)
    fail("expected " + std::to_string(expected_size) + " numbers, got " + std::to_string(out.size()));
  return out;
}

std::vector<std::string> YamlView::as_strings() const {
  if (node_.IsScalar()) return {as_string()};
  std::vector<std::string> out;
  for (const auto& item : items()) out.push_back(item.as_string());
  return out;
}

std::string YamlView::as_choice(const std::vector<std::string>& allowed) const {
  const std::string value = as_string();
  if (std::find(allowed.begin(), allowed.end(), value) != allowed.end()) return value;
  const std::string hint = closest_match(value, allowed);
  fail("'" + value + "' is not allowed" + did_you_mean(hint) + "; allowed: " + join_allowed(allowed));
}

}  // namespace plga
