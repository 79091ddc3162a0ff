// Loading the scenario a command names, personalised for --participant when it is one.
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "config/participants.hpp"

namespace plga::cli {

Scenario load_scenario(const std::filesystem::path& file, const Args& args, bool personal_only) {
  const Scenario scenario = Scenario::load(file, Catalog::standard());
  const std::string who = args.get("participant").value_or("");
  if (!scenario.personal && (who.empty() || personal_only)) return scenario;
  return for_participant(scenario, Participants::standard(), who);
}

}  // namespace plga::cli
