#include "policy/policy.hpp"

#include <chrono>
#include <cmath>
#include <cstring>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "lm/embeddings.hpp"
#include "policy/impl.hpp"

namespace plga::policy {
namespace {

std::string count(std::size_t n) { return std::to_string(n); }

void check_values(const std::vector<float>& values, const char* field, bool unit_range) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    const float v = values[i];
    if (!std::isfinite(v))
      throw UserError(std::string("policy dataset: field '") + field + "' value " + count(i) + " is not finite");
    if (unit_range && (v < 0.0f || v > 1.0f))
      throw UserError(std::string("policy dataset: field '") + field + "' value " + count(i) + " is " +
                      std::to_string(v) + ", outside [0, 1]");
  }
}

internal::Architecture architecture_of(const Dataset& d) {
  internal::Architecture a;
  a.channels = d.channels;
  a.height = d.height;
  a.width = d.width;
  a.action_dim = d.action_dim;
  a.text_dim = d.text_dim;
  return a;
}

}  // namespace

std::size_t Dataset::size() const { return action_dim > 0 ? actions.size() / std::size_t(action_dim) : 0; }

void Dataset::add(std::span<const float> image, std::span<const float> action, std::span<const float> text_embedding) {
  architecture_of(*this).validate();
  const std::size_t image_size = std::size_t(channels) * height * width;
  if (image.size() != image_size)
    throw UserError("policy dataset: an image holds " + count(image.size()) +
                    " values, expected channels * height * width = " + count(image_size));
  if (action.size() != std::size_t(action_dim))
    throw UserError("policy dataset: an action holds " + count(action.size()) +
                    " values, expected action_dim = " + count(std::size_t(action_dim)));
  if (text_embedding.size() != std::size_t(text_dim))
    throw UserError("policy dataset: a text embedding holds " + count(text_embedding.size()) +
                    " values, expected text_dim = " + count(std::size_t(text_dim)));
  images.insert(images.end(), image.begin(), image.end());
  actions.insert(actions.end(), action.begin(), action.end());
  text.insert(text.end(), text_embedding.begin(), text_embedding.end());
}

void Dataset::validate() const {
  architecture_of(*this).validate();
  if (actions.empty()) throw UserError("policy dataset: field 'actions' is empty: no demonstrations to train on");
  if (actions.size() % std::size_t(action_dim))
    throw UserError("policy dataset: field 'actions' holds " + count(actions.size()) +
                    " values, not a multiple of action_dim = " + count(std::size_t(action_dim)));
  const std::size_t n = size(), image_size = std::size_t(channels) * height * width;
  if (images.size() != n * image_size)
    throw UserError("policy dataset: field 'images' holds " + count(images.size()) +
                    " values, expected N * channels * height * width = " + count(n) + " * " + count(image_size) +
                    " = " + count(n * image_size) + " (N from 'actions')");
  if (text.size() != n * std::size_t(text_dim))
    throw UserError("policy dataset: field 'text' holds " + count(text.size()) + " values, expected N * text_dim = " +
                    count(n) + " * " + count(std::size_t(text_dim)) + " = " + count(n * std::size_t(text_dim)) +
                    (text_dim == 0 ? " (text_dim is 0: the mask policy takes no text)" : ""));
  check_values(images, "images", true);
  check_values(text, "text", false);
  check_values(actions, "actions", false);
}

void TrainSettings::validate() const {
  // bounded, so that a typo cannot ask for memory or time no machine has
  if (epochs < 0 || epochs > 100000)
    throw UserError("policy training: field 'epochs' must be in 0..100000, got " + std::to_string(epochs));
  if (batch < 1 || batch > 4096)
    throw UserError("policy training: field 'batch' must be in 1..4096, got " + std::to_string(batch));
  if (!(learning_rate > 0) || !std::isfinite(learning_rate))
    throw UserError("policy training: field 'learning_rate' must be positive and finite, got " +
                    std::to_string(learning_rate));
  if (threads < 1 || threads > 256)
    throw UserError("policy training: field 'threads' must be in 1..256, got " + std::to_string(threads));
}

Policy::Policy(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}

Policy Policy::train(const Dataset& data, const TrainSettings& settings, std::uint64_t seed, TrainReport* report) {
  data.validate();
  settings.validate();
  const auto arch = architecture_of(data);
  auto impl = std::make_shared<Impl>(Impl{internal::Weights(arch), internal::Normaliser::fit(data)});
  auto& w = impl->weights;
  const Rng root(seed);
  w.initialise(root.fork("init"));
  Rng draws = root.fork("batches");

  const std::size_t n = data.size(), image_size = std::size_t(arch.channels) * arch.height * arch.width;
  const int a = arch.action_dim, t = arch.text_dim, batch = settings.batch;
  const auto images = internal::to_channels_last(data.images.data(), int(n), arch.channels, arch.height, arch.width);
  std::vector<float> targets(data.actions.size());
  for (std::size_t i = 0; i < n; ++i)
    for (int j = 0; j < a; ++j)
      targets[i * a + j] = (data.actions[i * a + j] - impl->normaliser.mean[j]) / impl->normaliser.std[j];

  internal::use_threads(settings.threads);
  auto ws = internal::make_workspace(arch, batch);
  internal::Adam adam(w, settings.learning_rate);
  std::vector<float> xb(batch * image_size), tb(std::size_t(batch) * t), yb(std::size_t(batch) * a),
      out(std::size_t(batch) * a), grad_out(std::size_t(batch) * a);
  const std::size_t epoch_size = data.epoch_size ? data.epoch_size : n;
  const int steps_per_epoch = std::max<int>(1, int(epoch_size / std::size_t(batch)));

  TrainReport r;
  r.epoch_loss.reserve(settings.epochs);
  const auto start = std::chrono::steady_clock::now();
  for (int epoch = 0; epoch < settings.epochs; ++epoch) {
    double sum = 0;
    for (int s = 0; s < steps_per_epoch; ++s) {
      // a batch drawn with replacement, as the authors' trainer
      for (int j = 0; j < batch; ++j) {
        const std::size_t i = draws.index(n);
        std::memcpy(xb.data() + j * image_size, images.data() + i * image_size, image_size * sizeof(float));
        std::memcpy(yb.data() + std::size_t(j) * a, targets.data() + i * a, std::size_t(a) * sizeof(float));
        if (t) std::memcpy(tb.data() + std::size_t(j) * t, data.text.data() + i * t, std::size_t(t) * sizeof(float));
      }
      internal::forward(w, *ws, xb.data(), tb.data(), out.data(), true);
      sum += internal::loss_and_gradient(out.data(), yb.data(), batch, a, grad_out.data());
      adam.step(w, internal::backward(w, *ws, grad_out.data()));
      ++r.steps;
    }
    r.epoch_loss.push_back(sum / steps_per_epoch);
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.samples = std::int64_t(r.steps) * batch;
  r.final_loss = r.epoch_loss.empty() ? 0.0 : r.epoch_loss.back();
  if (report) *report = std::move(r);
  return Policy(std::move(impl));
}

std::vector<float> Policy::act(std::span<const float> image, std::span<const float> text) const {
  return act_batch(image, text, 1);
}

std::vector<float> Policy::act_batch(std::span<const float> images, std::span<const float> text, int n) const {
  const auto& arch = impl_->weights.arch;
  const std::size_t image_size = std::size_t(arch.channels) * arch.height * arch.width;
  if (n < 1) throw UserError("Policy::act: need at least one observation, got " + std::to_string(n));
  if (images.size() != std::size_t(n) * image_size)
    throw UserError("Policy::act: 'image' holds " + count(images.size()) + " values, expected " +
                    count(std::size_t(n)) + " * channels * height * width = " + count(std::size_t(n) * image_size));
  if (text.size() != std::size_t(n) * arch.text_dim)
    throw UserError("Policy::act: 'text' holds " + count(text.size()) + " values, expected " + count(std::size_t(n)) +
                    " * text_dim = " + count(std::size_t(n) * arch.text_dim) +
                    (arch.text_dim == 0 ? " (a mask policy takes no text)" : ""));
  // inference is tiny: one thread, which also keeps it independent of the training thread count
  internal::use_threads(1);
  // one channel is already channels-last
  std::vector<float> x;
  if (arch.channels > 1) x = internal::to_channels_last(images.data(), n, arch.channels, arch.height, arch.width);
  auto ws = internal::make_workspace(arch, n, false);
  std::vector<float> out(std::size_t(n) * arch.action_dim);
  internal::forward_eval(impl_->weights, *ws, arch.channels > 1 ? x.data() : images.data(), text.data(), out.data());
  const auto& z = impl_->normaliser;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const std::size_t j = i % std::size_t(arch.action_dim);
    out[i] = out[i] * z.std[j] + z.mean[j];
  }
  return out;
}

int Policy::channels() const { return impl_->weights.arch.channels; }
int Policy::height() const { return impl_->weights.arch.height; }
int Policy::width() const { return impl_->weights.arch.width; }
int Policy::action_dim() const { return impl_->weights.arch.action_dim; }
int Policy::text_dim() const { return impl_->weights.arch.text_dim; }
std::size_t Policy::parameter_count() const { return impl_->weights.parameter_count(); }

std::vector<float> encode_text(std::string_view command) {
  auto v = lm::Embeddings::standard().phrase(command);
  if (v.empty())
    throw UserError("encode_text: no word of the command '" + std::string(command) + "' is in the GloVe vocabulary");
  return v;
}

}  // namespace plga::policy
