// libFuzzer target: any bytes as a language model's reply, read by every reader a reply meets: the
// chat-completions body, the "Final answer: yes/no" reader and the preference-list reader. They never
// throw; what they return must hold their promises (scores of a list sum to 1, scrubbed text).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "lm/openai.hpp"
#include "lm/parsers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  (void)plga::lm::parse_final_answer(text);
  if (const auto list = plga::lm::parse_preferences(text)) {
    double sum = 0;
    for (const auto& [answer, score] : list->items) {
      if (!(score >= 0) || !std::isfinite(score)) std::abort();
      sum += score;
    }
    if (std::abs(sum - 1.0) > 1e-6) std::abort();
    (void)plga::lm::entropy_bits(list->scores());
  }
  const std::string secret = "sk-fuzz";
  const auto read = plga::lm::read_chat_reply(text, secret, "fallback-model");
  if (read.reply &&
      (read.reply->text.find(secret) != std::string::npos || read.reply->model.find(secret) != std::string::npos))
    std::abort();
  if (!read.reply && (read.error.empty() || read.error.find(secret) != std::string::npos)) std::abort();
  return 0;
}
