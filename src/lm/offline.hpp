#pragma once
// The `offline` backend: answers the paper's two prompts from their text alone, deterministically, with
// knowledge from WordNet (kinds of things, glosses, opposite qualities) and GloVe vectors (relatedness).
// It knows nothing of the benchmark: no table here names an object, a scenario or a preference, so it
// answers scenarios nobody has written yet. It is much weaker than GPT-4; `lm eval` says how much.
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
  std::string model() const override { return "offline-wordnet-glove-1"; }
  /// A prompt in neither of the paper's shapes gets a reply saying so (which the parsers cannot read).
  Outcome complete(const Request& request) override;

 private:
  struct Knowledge;
  std::unique_ptr<Knowledge> k_;
};

}  // namespace plga::lm
