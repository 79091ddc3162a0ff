#include "harness/run_dir.hpp"

#include "harness/record.hpp"

namespace plga::harness {
namespace fs = std::filesystem;

namespace results_layout {
fs::path record(const fs::path& out, const std::string& id) { return out / "items" / (id + ".json"); }
fs::path timing(const fs::path& out, const std::string& id) { return out / "items" / (id + ".timing.json"); }
fs::path image(const fs::path& out, const std::string& id, const std::string& what) {
  return out / "images" / (id + "." + what + ".png");
}
fs::path policies(const fs::path& out) { return out / "policies"; }
}  // namespace results_layout

nlohmann::json failed_record(const WorkItem& item, const std::string& error) {
  nlohmann::json record =
      RecordHead{item.scenario, item.participant, item.family, item.method, "", item.seed, {}}.to_json();
  record.update({{"tests", nlohmann::json::array()}, {"success_rate", 0.0}, {"error", error}});
  return record;
}

bool has_error(const nlohmann::json& record) { return !record.value("error", nlohmann::json(nullptr)).is_null(); }

}  // namespace plga::harness
