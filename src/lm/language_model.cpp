#include "lm/language_model.hpp"

#include <cstdint>
#include <limits>

#include "core/hash.hpp"

namespace plga::lm {

std::vector<Outcome> LanguageModel::complete_all(const std::vector<Request>& requests) {
  std::vector<Outcome> out;
  out.reserve(requests.size());
  for (const auto& r : requests) out.push_back(complete(r));
  return out;
}

nlohmann::json to_json(const Request& request) {
  nlohmann::json messages = nlohmann::json::array();
  for (const auto& m : request.messages) messages.push_back({{"role", m.role}, {"content", m.content}});
  nlohmann::json j = {{"messages", messages},
                      {"temperature", request.temperature},
                      {"max_tokens", request.max_tokens},
                      {"template_version", request.template_version}};
  j["seed"] = request.seed ? nlohmann::json(*request.seed) : nlohmann::json(nullptr);
  return j;
}

nlohmann::json canonical_json(const std::string& backend, const std::string& model, const Request& request) {
  nlohmann::json j = to_json(request);
  j["backend"] = backend;
  j["model"] = model;
  return j;
}

std::string cache_key(const std::string& backend, const std::string& model, const Request& request) {
  return sha256_hex(canonical_json(backend, model, request).dump());
}

nlohmann::json to_json(const Reply& r) {
  return {{"text", r.text},
          {"usage", {{"prompt_tokens", r.usage.prompt_tokens}, {"completion_tokens", r.usage.completion_tokens}}},
          {"model", r.model},
          {"system_fingerprint", r.system_fingerprint},
          {"latency_ms", r.latency_ms},
          {"attempts", r.attempts},
          {"from_cache", r.from_cache},
          {"cache_key", r.cache_key}};
}

namespace {

// a count read back: an integer within int's range (a float such as 1e300 would overflow the conversion)
int count_in(const nlohmann::json& j, const char* key, int otherwise) {
  if (!j.contains(key)) return otherwise;
  const nlohmann::json& v = j.at(key);
  if (!v.is_number_integer() || v.get<std::int64_t>() < std::numeric_limits<int>::min() ||
      v.get<std::int64_t>() > std::numeric_limits<int>::max() ||
      (v.is_number_unsigned() && v.get<std::uint64_t>() > std::uint64_t(std::numeric_limits<int>::max())))
    throw nlohmann::json::type_error::create(302, std::string(key) + " is not a count", &v);
  return v.get<int>();
}

}  // namespace

Reply reply_from_json(const nlohmann::json& j) {
  Reply r;
  r.text = j.at("text").get<std::string>();
  r.usage.prompt_tokens = count_in(j.at("usage"), "prompt_tokens", 0);
  r.usage.completion_tokens = count_in(j.at("usage"), "completion_tokens", 0);
  r.model = j.value("model", "");
  r.system_fingerprint = j.value("system_fingerprint", "");
  r.latency_ms = j.value("latency_ms", 0.0);
  r.attempts = count_in(j, "attempts", 1);
  r.from_cache = j.value("from_cache", false);
  r.cache_key = j.value("cache_key", "");
  return r;
}

nlohmann::json to_json(const Failure& f) {
  return {{"kind", f.kind}, {"message", f.message}, {"http_status", f.http_status}, {"attempts", f.attempts}};
}

}  // namespace plga::lm
