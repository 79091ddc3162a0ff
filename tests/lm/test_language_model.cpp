#include <catch2/catch.hpp>

#include "core/hash.hpp"
#include "lm/language_model.hpp"

using plga::lm::Request;

namespace {
Request question(const std::string& text) {
  Request r;
  r.messages = {{"system", "You are a robot."}, {"user", text}};
  r.template_version = "abstraction-1";
  return r;
}
}  // namespace

TEST_CASE("cache keys depend on the question, the model and the sampling, and nothing else") {
  const auto a = plga::lm::cache_key("openai", "gpt-4", question("bring me a tomato"));
  REQUIRE(a.size() == 64);
  REQUIRE(a == plga::lm::cache_key("openai", "gpt-4", question("bring me a tomato")));
  REQUIRE(a != plga::lm::cache_key("openai", "gpt-4", question("bring me a peach")));
  REQUIRE(a != plga::lm::cache_key("openai", "gpt-4o", question("bring me a tomato")));
  REQUIRE(a != plga::lm::cache_key("offline", "gpt-4", question("bring me a tomato")));
  Request warmer = question("bring me a tomato");
  warmer.temperature = 0.7;
  REQUIRE(a != plga::lm::cache_key("openai", "gpt-4", warmer));
  Request seeded = question("bring me a tomato");
  seeded.seed = 3;
  REQUIRE(a != plga::lm::cache_key("openai", "gpt-4", seeded));
  Request newer = question("bring me a tomato");
  newer.template_version = "abstraction-2";
  REQUIRE(a != plga::lm::cache_key("openai", "gpt-4", newer));
}

TEST_CASE("the SHA-256 behind the keys is the standard one") {
  REQUIRE(plga::sha256_hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}
