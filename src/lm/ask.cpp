#include "lm/ask.hpp"

namespace plga::lm {

Request reask(const Request& request, int k) {
  Request r = request;
  if (k > 0) r.seed = request.seed.value_or(0) + k;
  return r;
}

namespace {

// ask until `parse` reads the reply; a backend failure ends the asking at once (retries live in the backend)
template <class Parse>
auto ask_until(LanguageModel& model, const Request& request, int max_asks, AskRecord& record, Parse parse)
    -> decltype(parse(std::string())) {
  for (int k = 0; k < max_asks; ++k) {
    const Outcome outcome = model.complete(reask(request, k));
    ++record.asks;
    if (!outcome.ok()) {
      record.failure = outcome.failure.kind + ": " + outcome.failure.message;
      record.unanswered = true;
      return {};
    }
    const Reply& reply = *outcome.reply;
    if (!reply.cache_key.empty()) record.cache_keys.push_back(reply.cache_key);
    record.usage.prompt_tokens += reply.usage.prompt_tokens;
    record.usage.completion_tokens += reply.usage.completion_tokens;
    record.last_reply = reply.text;
    if (auto parsed = parse(reply.text)) return parsed;
    ++record.parse_failures;
  }
  record.failure = "parse: no readable answer in " + std::to_string(max_asks) + " asks";
  return {};
}

}  // namespace

YesNo ask_yes_no(LanguageModel& model, const Request& request, int max_asks) {
  YesNo out;
  out.answer =
      ask_until(model, request, max_asks, out.record, [](const std::string& t) { return parse_final_answer(t); });
  return out;
}

Preferences ask_preferences(LanguageModel& model, const Request& request, int max_asks) {
  Preferences out;
  out.list = ask_until(model, request, max_asks, out.record, [](const std::string& t) { return parse_preferences(t); });
  return out;
}

}  // namespace plga::lm
