#include "abstraction/human.hpp"

#include <algorithm>
#include <istream>
#include <ostream>
#include <sstream>

#include "core/error.hpp"

namespace plga::abstraction {
namespace {

class Simulated : public Human {
 public:
  Simulated(std::string who, std::string answer, RelevantFeatures ticks)
      : who_(std::move(who)), answer_(std::move(answer)), ticks_(std::move(ticks)) {}
  std::string name() const override { return who_; }
  std::string preference(const std::string&) override { return answer_; }
  RelevantFeatures features(const std::string&, const std::vector<std::string>&,
                            const std::vector<std::string>&) override {
    return ticks_;
  }

 private:
  std::string who_, answer_;
  RelevantFeatures ticks_;
};

std::vector<std::string> split_list(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  std::string item;
  while (std::getline(s, item, ',')) {
    const auto b = item.find_first_not_of(" \t"), e = item.find_last_not_of(" \t\r");
    if (b != std::string::npos) out.push_back(item.substr(b, e - b + 1));
  }
  return out;
}

class Tty : public Human {
 public:
  Tty(std::istream& in, std::ostream& out) : in_(in), out_(out) {}
  std::string name() const override { return "tty"; }
  std::string preference(const std::string& command) override {
    out_ << "The robot was told \"" << command << "\". What do you prefer when you say that? > " << std::flush;
    std::string line;
    if (!std::getline(in_, line)) throw UserError("--human tty: no answer on standard input");
    return line;
  }
  RelevantFeatures features(const std::string& command, const std::vector<std::string>& types,
                            const std::vector<std::string>& textures) override {
    RelevantFeatures f;
    f.types = pick("object types", command, types, false);
    f.textures = pick("textures (or 'all')", command, textures, true);
    if (f.textures.size() == 1 && f.textures.front() == "all") {
      f.textures.clear();
      f.all_textures = true;
    }
    return f;
  }

 private:
  std::vector<std::string> pick(const std::string& what, const std::string& command,
                                const std::vector<std::string>& options, bool all_allowed) {
    for (;;) {
      out_ << "For \"" << command << "\", which " << what << " matter? Choose from: ";
      for (std::size_t i = 0; i < options.size(); ++i) out_ << (i ? ", " : "") << options[i];
      out_ << "\n> " << std::flush;
      std::string line;
      if (!std::getline(in_, line)) throw UserError("--human tty: no answer on standard input");
      std::vector<std::string> chosen = split_list(line), unknown;
      const bool all = all_allowed && chosen.size() == 1 && chosen.front() == "all";
      for (const auto& c : chosen)
        if (!all && std::find(options.begin(), options.end(), c) == options.end()) unknown.push_back(c);
      if (unknown.empty()) return chosen;
      out_ << "not among the choices: " << join_allowed(unknown) << "\n";
    }
  }
  std::istream& in_;
  std::ostream& out_;
};

}  // namespace

int words_typed(const std::string& answer) {
  std::stringstream s(answer);
  std::string word;
  int n = 0;
  while (s >> word) ++n;
  return n;
}

int features_ticked(const RelevantFeatures& features) {
  return static_cast<int>(features.types.size()) +
         (features.all_textures ? 1 : static_cast<int>(features.textures.size()));
}

std::unique_ptr<Human> simulated_human(const Scenario& scenario, const Participants& participants) {
  if (!scenario.personal)
    return std::make_unique<Simulated>("scenario:" + scenario.name, scenario.preference, scenario.relevant);
  PLGA_CHECK(!scenario.participant.empty(), "personalised scenarios are resolved for a participant first");
  const ParticipantPreference& p = participants.preference(scenario.participant, scenario);
  return std::make_unique<Simulated>(scenario.participant, p.answer, p.features);
}

std::unique_ptr<Human> tty_human(std::istream& in, std::ostream& out) { return std::make_unique<Tty>(in, out); }

const std::vector<std::string>& human_kinds() {
  static const std::vector<std::string> kinds = {"simulated", "tty"};
  return kinds;
}

const std::string& name_of(HumanKind kind) { return human_kinds()[static_cast<std::size_t>(kind)]; }

HumanKind parse_human(const std::string& name, const std::string& where) {
  const auto& kinds = human_kinds();
  const auto it = std::find(kinds.begin(), kinds.end(), name);
  if (it == kinds.end())
    throw UserError(where + " '" + name + "' is not known" + did_you_mean(closest_match(name, kinds)) +
                    "; allowed: " + join_allowed(kinds));
  return static_cast<HumanKind>(it - kinds.begin());
}

std::unique_ptr<Human> make_human(HumanKind kind, const Scenario& scenario, std::istream& in, std::ostream& out) {
  switch (kind) {
    case HumanKind::simulated: return simulated_human(scenario, Participants::standard());
    case HumanKind::tty: return tty_human(in, out);
  }
  throw InternalError("a HumanKind without a human");
}

}  // namespace plga::abstraction
