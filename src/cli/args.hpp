#pragma once
// Command-line arguments: one positional file and --flag value pairs, checked against what a command allows.
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace plga::cli {

class Args {
 public:
  /// Parse argv after the command name. `flags` lists the allowed --flags (each takes a value), `switches`
  /// the allowed value-less ones; a UserError names any other.
  Args(const std::string& command, const std::vector<std::string>& argv, const std::vector<std::string>& flags,
       const std::vector<std::string>& switches = {});

  const std::vector<std::string>& positional() const { return positional_; }
  /// The single positional argument (e.g. the scenario file); UserError if missing or doubled.
  std::string one_positional(const std::string& what) const;
  std::optional<std::string> get(const std::string& flag) const;
  /// Whether a switch was given.
  bool has(const std::string& flag) const { return values_.count(flag) > 0; }
  std::string require(const std::string& flag) const;
  /// An unsigned 64-bit integer flag.
  std::uint64_t get_u64(const std::string& flag, std::uint64_t fallback) const;

 private:
  std::string command_;
  std::vector<std::string> positional_;
  std::map<std::string, std::string> values_;
};

}  // namespace plga::cli
