#include "cli/args.hpp"

#include <algorithm>
#include <cstdint>

#include "core/error.hpp"
#include "core/io.hpp"

namespace plga::cli {

Args::Args(const std::string& command, const std::vector<std::string>& argv, const std::vector<std::string>& flags,
           const std::vector<std::string>& switches)
    : command_(command) {
  // arguments end up in records and reports, which are UTF-8 JSON
  for (std::size_t i = 0; i < argv.size(); ++i)
    if (first_invalid_utf8(argv[i]) != std::string::npos)
      throw UserError(command_ + ": argument " + std::to_string(i + 1) + " is not UTF-8 text");
  for (std::size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a.rfind("--", 0) != 0) {
      positional_.push_back(a);
      continue;
    }
    std::string flag = a.substr(2), value;
    const auto eq = flag.find('=');
    if (std::find(switches.begin(), switches.end(), flag.substr(0, eq)) != switches.end()) {
      if (eq != std::string::npos) throw UserError(command_ + ": --" + flag.substr(0, eq) + " takes no value");
      if (values_.count(flag)) throw UserError(command_ + ": --" + flag + " is given twice");
      values_[flag] = "";
      continue;
    }
    if (eq != std::string::npos) {
      value = flag.substr(eq + 1);
      flag = flag.substr(0, eq);
    } else if (i + 1 < argv.size()) {
      value = argv[++i];
    } else {
      throw UserError(command_ + ": --" + flag + " needs a value");
    }
    if (std::find(flags.begin(), flags.end(), flag) == flags.end()) {
      std::vector<std::string> dashed;
      for (const auto& f : flags) dashed.push_back("--" + f);
      for (const auto& f : switches) dashed.push_back("--" + f);
      const std::string hint = closest_match("--" + flag, dashed);
      throw UserError(command_ + ": unknown option --" + flag + (hint.empty() ? "" : " (did you mean " + hint + "?)") +
                      "; allowed: " + join_allowed(dashed));
    }
    if (values_.count(flag)) throw UserError(command_ + ": --" + flag + " is given twice");
    values_[flag] = value;
  }
}

std::string Args::one_positional(const std::string& what) const {
  if (positional_.size() != 1)
    throw UserError(command_ + ": expected one " + what + ", got " + std::to_string(positional_.size()) +
                    " positional arguments");
  return positional_.front();
}

std::optional<std::string> Args::get(const std::string& flag) const {
  const auto it = values_.find(flag);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::string Args::require(const std::string& flag) const {
  auto v = get(flag);
  if (!v || v->empty()) throw UserError(command_ + ": --" + flag + " is required");
  return *v;
}

std::uint64_t Args::get_u64(const std::string& flag, std::uint64_t fallback) const {
  auto v = get(flag);
  if (!v) return fallback;
  std::size_t used = 0;
  try {
    if (!v->empty() && (*v)[0] != '-') {
      const unsigned long long n = std::stoull(*v, &used);
      if (used == v->size()) return n;
    }
  } catch (const std::exception&) {
  }
  throw UserError(command_ + ": --" + flag + " must be a non-negative integer, got '" + *v + "'");
}

}  // namespace plga::cli
