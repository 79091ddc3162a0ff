#include "lm/oracle.hpp"

#include "lm/prompts.hpp"

#include <algorithm>

namespace plga::lm {
namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

Outcome answer(const std::string& text, const std::string& model) {
  Reply r;
  r.text = text;
  r.model = model;
  return Outcome::success(r);
}

}  // namespace

Outcome OracleModel::complete(const Request& request) {
  const std::string& version = request.template_version;
  const std::string user = request.messages.empty() ? "" : request.messages.back().content;
  const std::string note = "Oracle (upper bound): answered from the scenario's ground truth.\n";

  if (ends_with(version, "/preference")) {
    nlohmann::json list = nlohmann::json::array({nlohmann::json::array({truth_.preference, 1.0})});
    return answer(note + list.dump(), model());
  }
  const bool with_preference = ends_with(version, "/abstraction+preference");
  if (!with_preference && !ends_with(version, "/abstraction"))
    return Outcome::failed(
        {"request", "the oracle answers only the paper's two prompts (template version '" + version + "')", 0, 1});

  const auto q = read_abstraction_question(user);
  if (!q) return Outcome::failed({"request", "no 'could the target object have ...' question in the prompt", 0, 1});
  const bool about_type = q->about_type;
  const std::string& candidate = q->candidate;
  const RelevantFeatures& truth = with_preference ? truth_.relevant : truth_.language_relevant;
  const auto& list = about_type ? truth.types : truth.textures;
  const bool yes = (!about_type && truth.all_textures) || std::find(list.begin(), list.end(), candidate) != list.end();
  return answer(note + "Final answer: " + (yes ? "yes" : "no"), model());
}

}  // namespace plga::lm
