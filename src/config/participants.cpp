#include "config/participants.hpp"

#include <algorithm>

#include "config/yaml_reader.hpp"
#include "core/error.hpp"
#include "core/io.hpp"

namespace plga {

Participants Participants::load_dir(const std::filesystem::path& dir, const Catalog& catalog) {
  if (!std::filesystem::is_directory(
          path_status(dir, "participants directory", "a directory of participant .yaml files")))
    throw UserError("participants directory '" + dir.string() + "' does not exist");
  std::vector<std::filesystem::path> files;
  std::error_code ec;
  for (auto it = std::filesystem::directory_iterator(dir, ec); !ec && it != std::filesystem::directory_iterator();
       it.increment(ec))
    if (it->path().extension() == ".yaml") files.push_back(it->path());
  if (ec) throw UserError(path_error(dir, "participants directory", ec, "a directory of participant .yaml files"));
  std::sort(files.begin(), files.end());
  if (files.empty()) throw UserError("participants directory '" + dir.string() + "' holds no .yaml file");

  Participants out;
  out.dir_ = dir;
  for (const auto& file : files) {
    const YamlView root = YamlView::load_file(file);
    root.expect_keys({"name", "about", "scenarios"});
    Participant p;
    p.file = file;
    p.name = root["name"].as_name();
    if (p.name + ".yaml" != file.filename().string())
      root["name"].fail("the name must match the file name ('" + file.stem().string() + "')");
    if (auto about = root.get("about")) p.about = about->as_string();
    for (const auto& [scenario, entry] : root["scenarios"].entries()) {
      entry.expect_keys({"answer", "features", "choice"});
      ParticipantPreference pref;
      pref.where = entry.where();
      pref.answer = entry["answer"].as_string();
      if (pref.answer.empty()) entry["answer"].fail("expected the preference in the participant's words");
      pref.features = load_relevant(entry["features"], catalog);
      pref.choice = entry.get("choice") ? load_relevant(entry["choice"], catalog) : pref.features;
      p.scenarios.emplace(scenario, std::move(pref));
    }
    out.people_.push_back(std::move(p));
  }
  return out;
}

const Participants& Participants::standard() {
  static const Participants participants = load_dir(assets_dir() / "participants", Catalog::standard());
  return participants;
}

const Participant& Participants::get(const std::string& name) const {
  std::vector<std::string> names;
  for (const auto& p : people_) {
    if (p.name == name) return p;
    names.push_back(p.name);
  }
  throw UserError("unknown participant '" + name + "' in " + dir_.string() + did_you_mean(closest_match(name, names)) +
                  "; allowed: " + join_allowed(names));
}

const ParticipantPreference& Participants::preference(const std::string& name, const Scenario& scenario) const {
  const Participant& p = get(name);
  const auto it = p.scenarios.find(scenario.name);
  if (it == p.scenarios.end())
    throw UserError(p.file.string() + ": participant '" + name + "' has no entry for the personalised scenario '" +
                    scenario.name + "' (add it under 'scenarios:')");
  return it->second;
}

Scenario for_participant(const Scenario& scenario, const Participants& participants, const std::string& participant) {
  if (!scenario.personal) {
    if (!participant.empty())
      throw UserError("scenario '" + scenario.name + "' is not personalised; it takes no participant (got '" +
                      participant + "')");
    return scenario;
  }
  PLGA_CHECK(!participants.all().empty(), "load_dir refuses an empty directory");
  const std::string who = participant.empty() ? participants.all().front().name : participant;
  return scenario.for_participant(who, participants.preference(who, scenario));
}

}  // namespace plga
