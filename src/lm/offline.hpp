#pragma once
// The `offline` backend: reads the paper's two prompts (or rewordings of them) and answers deterministically
// from lexical knowledge (lm/lexicon.hpp: WordNet and GloVe). The preference is the concept that separates
// what the two scenes contrast, stated in plain English with probabilities from the separation evidence;
// the abstraction answers read that concept back. It knows nothing of the benchmark: no table here names an
// object, a scenario or a preference. It is much weaker than GPT-4; `lm eval` and docs/lm.md say how much.
#include <memory>
#include <string>

#include "lm/embeddings.hpp"
#include "lm/language_model.hpp"
#include "lm/wordnet.hpp"

namespace plga::lm {

class OfflineModel : public LanguageModel {
 public:
  /// Uses WordNet::standard() and Embeddings::standard() (loaded once per process).
  OfflineModel();
  OfflineModel(const WordNet& wordnet, const Embeddings& embeddings);
  ~OfflineModel() override;
  std::string backend() const override { return "offline"; }
  std::string model() const override { return "offline-concepts-6"; }
  /// A prompt in neither of the paper's shapes gets a reply saying so (which the parsers cannot read).
  Outcome complete(const Request& request) override;

 private:
  struct Knowledge;
  std::unique_ptr<Knowledge> k_;
};

}  // namespace plga::lm
