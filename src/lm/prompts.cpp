#include "lm/prompts.hpp"

#include <cctype>
#include <regex>
#include <set>

#include "config/yaml_reader.hpp"
#include "core/hash.hpp"
#include "core/io.hpp"

namespace plga::lm {
namespace {

// the slots each template may use: a template naming any other slot is refused at load
const std::map<std::string, std::set<std::string>>& allowed_slots() {
  static const std::map<std::string, std::set<std::string>> slots = {
      {"preference.system", {"scene_intersection", "scene1_difference", "scene2_difference", "rule"}},
      {"preference.user", {"scene_intersection", "scene1_difference", "scene2_difference", "rule"}},
      {"abstraction.system", {"object_list", "object_colors"}},
      {"abstraction.user", {"rule", "group", "candidate", "object_list", "object_colors"}},
      {"abstraction.user_with_preference",
       {"rule", "group", "candidate", "preference", "object_list", "object_colors"}},
  };
  return slots;
}

std::set<std::string> slots_in(const std::string& text) {
  std::set<std::string> out;
  static const std::regex slot(R"(\{([a-z0-9_]+)\})");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), slot); it != std::sregex_iterator(); ++it)
    out.insert((*it)[1].str());
  return out;
}

}  // namespace

std::string fill_slots(const std::string& text, const std::map<std::string, std::string>& values) {
  std::string out;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t open = text.find('{', at);
    const std::size_t close = open == std::string::npos ? std::string::npos : text.find('}', open);
    if (close == std::string::npos) {
      out += text.substr(at);
      break;
    }
    const std::string name = text.substr(open + 1, close - open - 1);
    const auto it = values.find(name);
    const bool is_slot =
        !name.empty() && name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") == std::string::npos;
    out += text.substr(at, open - at);
    if (is_slot) {
      PLGA_CHECK(it != values.end(), "prompt slot {" + name + "} has no value");
      out += it->second;
    } else {
      out += text.substr(open, close - open + 1);  // braces that are not a slot, e.g. JSON in the text
    }
    at = close + 1;
  }
  return out;
}

std::optional<AbstractionQuestion> read_abstraction_question(const std::string& user_text) {
  // Read, not matched to one template: the command and the preference are the quoted texts after those
  // words, the candidate the last quoted text that "type", "kind" or "colo(u)r" comes just before ("could
  // the target object have object color "green"?", "Command: "..." ... be of colour "green"?").
  static const std::regex command(R"re((?:command|instruction)[^"]{0,40}"([^"]*)")re", std::regex::icase);
  static const std::regex preference(R"re(preference[^"]{0,40}"([^"]*)")re", std::regex::icase);
  static const std::regex quoted(R"re("([^"]*)")re");
  std::smatch mc, mp;
  if (!std::regex_search(user_text, mc, command)) return std::nullopt;
  std::string candidate;
  bool colour = false, found = false;
  for (auto it = std::sregex_iterator(user_text.begin(), user_text.end(), quoted); it != std::sregex_iterator(); ++it) {
    const auto at = std::size_t(it->position(0));
    std::string before;
    for (char c : user_text.substr(at > 40 ? at - 40 : 0, at > 40 ? 40 : at))
      before += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    const bool is_colour = before.find("colo") != std::string::npos;
    if (is_colour || before.find("type") != std::string::npos || before.find("kind") != std::string::npos)
      candidate = (*it)[1].str(), colour = is_colour, found = true;
  }
  if (!found) return std::nullopt;
  AbstractionQuestion q;
  q.rule = mc[1].str();
  q.about_type = !colour;
  q.candidate = candidate;
  if (std::regex_search(user_text, mp, preference)) q.preference = mp[1].str();
  return q;
}

std::string list_text(const std::vector<std::string>& items) {
  if (items.empty()) return "(none)";
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + items[i];
  return out;
}

PromptTemplates PromptTemplates::load(const std::filesystem::path& file) {
  const YamlView root = YamlView::load_file(file);
  root.expect_keys({"version", "preference", "abstraction"});
  PromptTemplates t;
  std::string all;
  const std::string version = root["version"].as_string();
  for (const auto& [section, keys] : std::vector<std::pair<std::string, std::vector<std::string>>>{
           {"preference", {"system", "user"}}, {"abstraction", {"system", "user", "user_with_preference"}}}) {
    const YamlView block = root[section];
    block.expect_keys(keys);
    for (const auto& key : keys) {
      const YamlView v = block[key];
      const std::string text = v.as_string();
      const std::string name = section + "." + key;
      for (const auto& slot : slots_in(text))
        if (!allowed_slots().at(name).count(slot)) {
          std::vector<std::string> allowed(allowed_slots().at(name).begin(), allowed_slots().at(name).end());
          v.fail("unknown slot {" + slot + "}; allowed here: " + join_allowed(allowed));
        }
      t.text_[name] = text;
      all += name + "\n" + text + "\n";
    }
  }
  t.version_ = version + "+" + sha256_hex(all).substr(0, 8);
  return t;
}

const PromptTemplates& PromptTemplates::standard() {
  static const PromptTemplates t = load(assets_dir() / "prompts" / "plga.yaml");
  return t;
}

Request PromptTemplates::preference_request(const PreferenceQuery& q) const {
  const std::map<std::string, std::string> values = {{"scene_intersection", list_text(q.intersection)},
                                                     {"scene1_difference", list_text(q.scene1_only)},
                                                     {"scene2_difference", list_text(q.scene2_only)},
                                                     {"rule", q.rule}};
  Request r;
  r.messages = {{"system", fill_slots(text_.at("preference.system"), values)},
                {"user", fill_slots(text_.at("preference.user"), values)}};
  r.template_version = version_ + "/preference";
  return r;
}

Request PromptTemplates::abstraction_request(const AbstractionQuery& q) const {
  std::map<std::string, std::string> values = {{"object_list", list_text(q.object_list)},
                                               {"object_colors", list_text(q.object_colors)},
                                               {"rule", q.rule},
                                               {"group", q.group()},
                                               {"candidate", q.candidate}};
  const bool with_preference = q.preference.has_value();
  if (with_preference) values["preference"] = *q.preference;
  Request r;
  r.messages = {{"system", fill_slots(text_.at("abstraction.system"), values)},
                {"user", fill_slots(text_.at(with_preference ? "abstraction.user_with_preference" : "abstraction.user"),
                                    values)}};
  r.template_version = version_ + (with_preference ? "/abstraction+preference" : "/abstraction");
  return r;
}

}  // namespace plga::lm
