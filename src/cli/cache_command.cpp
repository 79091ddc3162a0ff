// plga-bench cache stats|export|merge: look into a response cache, write a clean copy of it, merge several.
#include <algorithm>
#include <iostream>
#include <sstream>

#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "core/error.hpp"
#include "lm/cache.hpp"

namespace plga::cli {
namespace {

namespace fs = std::filesystem;

// a left-aligned text table, columns as wide as their widest cell
std::string table(const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> widths;
  for (const auto& row : rows) {
    widths.resize(std::max(widths.size(), row.size()), 0);
    for (std::size_t c = 0; c < row.size(); ++c) widths[c] = std::max(widths[c], row[c].size());
  }
  std::ostringstream out;
  for (const auto& row : rows) {
    std::string line;
    for (std::size_t c = 0; c < row.size(); ++c) {
      line += row[c];
      if (c + 1 < row.size()) line += std::string(widths[c] - row[c].size() + 2, ' ');
    }
    out << "  " << line << "\n";
  }
  return out.str();
}

int stats(std::vector<std::string> argv) {
  // --json is a switch; Args only knows flags with values
  const auto json_flag = std::remove(argv.begin(), argv.end(), "--json");
  const bool as_json = json_flag != argv.end();
  argv.erase(json_flag, argv.end());
  const Args args("cache stats", argv, {});
  const lm::CacheStats s = lm::cache_stats(args.one_positional("cache file"));
  if (as_json) {
    std::cout << lm::to_json(s).dump(2) << "\n";
    return 0;
  }
  std::cout << "cache " << s.path.string() << "\n"
            << table({{"entries", std::to_string(s.entries)},
                      {"distinct keys", std::to_string(s.distinct_keys)},
                      {"torn lines", std::to_string(s.torn_lines)},
                      {"invalid lines", std::to_string(s.invalid_lines)},
                      {"bytes", std::to_string(s.bytes)}});
  if (!s.per_model.empty()) {
    std::vector<std::vector<std::string>> rows = {{"backend", "model", "entries", "distinct keys"}};
    for (const auto& [model_id, counts] : s.per_model)
      rows.push_back({model_id.first, model_id.second, std::to_string(counts.first), std::to_string(counts.second)});
    std::cout << "\n" << table(rows);
  }
  return 0;
}

void print_report(const std::string& what, const lm::CopyReport& r, const fs::path& out) {
  std::cout << what << ": wrote " << r.written << " entries to " << lm::cache_file_path(out).string() << " ("
            << r.duplicates << " duplicate keys and " << r.skipped << " torn or invalid lines dropped)\n";
}

int export_cache(const std::vector<std::string>& argv) {
  const Args args("cache export", argv, {"out"});
  const std::string in = args.one_positional("cache file");
  const fs::path out = args.require("out");
  print_report("cache export", lm::merge_caches({in}, out), out);
  return 0;
}

int merge(const std::vector<std::string>& argv) {
  const Args args("cache merge", argv, {});
  const auto& files = args.positional();
  if (files.size() < 2)
    throw UserError("cache merge: expected OUT and at least one IN file (plga-bench cache merge OUT IN...), got " +
                    std::to_string(files.size()) + " positional arguments");
  const std::vector<fs::path> inputs(files.begin() + 1, files.end());
  print_report("cache merge", lm::merge_caches(inputs, files.front()), files.front());
  return 0;
}

}  // namespace

int cache_command(const std::vector<std::string>& argv) {
  const std::vector<std::string> subcommands = {"stats", "export", "merge"};
  if (argv.empty()) throw UserError("cache: expected a subcommand: " + join_allowed(subcommands));
  const std::string& sub = argv.front();
  const std::vector<std::string> rest(argv.begin() + 1, argv.end());
  if (sub == "stats") return stats(rest);
  if (sub == "export") return export_cache(rest);
  if (sub == "merge") return merge(rest);
  const std::string hint = closest_match(sub, subcommands);
  throw UserError("cache: unknown subcommand '" + sub + "'" + did_you_mean(hint) +
                  "; allowed: " + join_allowed(subcommands));
}

}  // namespace plga::cli
