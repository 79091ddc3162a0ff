#pragma once
// The behaviour-cloning policies of the paper: the authors' small CNN on a 36 x 72 observation, alone (the
// mask policy of LGA and PLGA) or with a sentence embedding of the command (GCBC), trained with Adam on the
// demonstrations. libtorch stays behind this header (pimpl): including it pulls in no torch header.
//
// Determinism: every random draw (weight initialisation, batch indices) comes from a plga::Rng seeded by
// the caller; torch's global generator is never used. The same data, settings and seed give bit-identical
// weights on the same machine for the same TrainSettings::threads, also when several policies train at once
// in threads of one process.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace plga::policy {

/// Demonstrations to train on: N observations (an image, and for GCBC the command's embedding) with the
/// demonstrated actions in raw units. The policy standardises each action dimension itself.
struct Dataset {
  int channels = 1;            ///< 1 for a mask, 3 for RGB
  int height = 36;             ///< image rows; the paper's 36 (any size from 36 x 36 up works, the CNN adapts)
  int width = 72;              ///< image columns; the paper's 72
  int action_dim = 12;         ///< action components (12 for pick/place: two positions and two quaternions)
  int text_dim = 0;            ///< 0: the mask policy, no language; > 0: GCBC with a text embedding of this size
  std::vector<float> images;   ///< N * channels * height * width, row-major (N, C, H, W), values in [0, 1]
  std::vector<float> text;     ///< N * text_dim (GCBC only), e.g. encode_text() of each command
  std::vector<float> actions;  ///< N * action_dim, raw units (metres, radians, quaternion components)
  /// Samples an epoch stands for; 0: N. The choose head makes one sample per thing of each demonstration
  /// and sets this to the number of demonstrations, so an epoch costs what it costs the regress head.
  std::size_t epoch_size = 0;

  /// N: the number of demonstrations, actions.size() / action_dim.
  std::size_t size() const;
  /// Append one demonstration; the spans must have the sizes above (UserError otherwise).
  void add(std::span<const float> image, std::span<const float> action, std::span<const float> text_embedding = {});
  /// UserError naming the field when the sizes disagree, a value is not finite, an image value is outside
  /// [0, 1], or the set is empty.
  void validate() const;
};

/// Training hyper-parameters; the defaults are the paper's.
struct TrainSettings {
  int epochs = 750;             ///< each epoch is max(1, epoch size / batch) batches; 0 keeps the initial weights
  int batch = 10;               ///< samples per batch, drawn uniformly WITH replacement
  double learning_rate = 1e-3;  ///< Adam (betas 0.9 and 0.999, eps 1e-8, no weight decay)
  int threads = 1;              ///< intra-op threads of the convolutions (oneDNN); keep it fixed to compare runs

  /// UserError naming the field for a value out of range.
  void validate() const;
};

/// What a training run did.
struct TrainReport {
  int steps = 0;                   ///< optimiser steps
  std::int64_t samples = 0;        ///< steps * batch
  double seconds = 0;              ///< wall time of the optimisation loop (set-up excluded)
  double final_loss = 0;           ///< mean loss of the last epoch (0 when epochs = 0)
  std::vector<double> epoch_loss;  ///< mean batch loss of every epoch: L2 norm of the standardised action error
};

/// A trained policy: immutable, cheap to copy (copies share the weights), act() is safe from many threads.
class Policy {
 public:
  /// Train a fresh network on `data` (validated) with `settings`; `seed` draws the initial weights and the
  /// batches. Architecture: Conv(C->32, k8, s4)-ReLU-BN, Conv(32->64, k4, s2)-ReLU-BN,
  /// Conv(64->32, k3, s1)-LeakyReLU-BN, flatten (160 at 36 x 72); mask policy (text_dim = 0):
  /// Linear(160->A); GCBC: Linear(160->100), concatenated with the text, Linear(100+T->100)-ReLU-Linear(100->A).
  /// Linear weights orthogonal, their biases zero; convolutions as torch's defaults. Loss: batch mean of the
  /// L2 norm of the standardised action error.
  static Policy train(const Dataset& data, const TrainSettings& settings, std::uint64_t seed,
                      TrainReport* report = nullptr);

  /// The action for one observation, in the raw units of the training actions. `image` holds
  /// channels * height * width values (C, H, W); `text` text_dim values for GCBC and is empty otherwise.
  std::vector<float> act(std::span<const float> image, std::span<const float> text = {}) const;
  /// Actions for n observations at once: n * action_dim values, row by row (act()'s, up to float rounding).
  /// `images` holds n images, `text` n embeddings for GCBC.
  std::vector<float> act_batch(std::span<const float> images, std::span<const float> text, int n) const;

  /// SHA-256 over every parameter and batch-norm running statistic (float32, little-endian, torch's
  /// layouts and order): equal hashes mean bit-identical networks.
  std::string weights_sha256() const;

  /// Write architecture, action normalisation and weights to `file` (atomically; a small binary with a
  /// JSON header and a checksum).
  void save(const std::filesystem::path& file) const;
  /// Read a file written by save(); a UserError names the file when it is missing, truncated or corrupt.
  static Policy load(const std::filesystem::path& file);

  int channels() const;
  int height() const;
  int width() const;
  int action_dim() const;
  int text_dim() const;
  /// Trainable parameters (weights, biases, batch-norm scales and shifts).
  std::size_t parameter_count() const;

  struct Impl;  // policy/network.hpp

 private:
  explicit Policy(std::shared_ptr<const Impl> impl);
  std::shared_ptr<const Impl> impl_;
};

/// GCBC's text encoder: the mean of the GloVe vectors (lm::Embeddings::standard(), 100-d) of the command's
/// known words, scaled to unit length. It stands in for the authors' all-MiniLM-L6-v2 sentence embedding
/// (384-d), which needs model weights this project cannot fetch. A UserError names the command when none
/// of its words is known.
std::vector<float> encode_text(std::string_view command);

}  // namespace plga::policy
