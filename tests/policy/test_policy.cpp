#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <thread>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "policy/network.hpp"
#include "policy/policy.hpp"
#include "policy/training_cache.hpp"
#include "support.hpp"

using plga::UserError;
using plga::policy::Dataset;
using plga::policy::Policy;
using plga::policy::TrainReport;
using plga::policy::TrainSettings;

namespace {

// n distinct masks of 2-4 filled rectangles (or RGB noise), each with its own target action
Dataset synthetic(int n, int channels = 1, int text_dim = 0, std::uint64_t seed = 1, int action_dim = 12) {
  plga::Rng rng(seed);
  Dataset d;
  d.channels = channels;
  d.action_dim = action_dim;
  d.text_dim = text_dim;
  const int h = d.height, w = d.width;
  for (int i = 0; i < n; ++i) {
    std::vector<float> image(std::size_t(channels) * h * w, 0.0f);
    if (channels == 1) {
      const int rects = 2 + int(rng.index(3));
      for (int r = 0; r < rects; ++r) {
        const int y0 = int(rng.index(h - 4)), x0 = int(rng.index(w - 4));
        const int rh = 3 + int(rng.index(9)), rw = 3 + int(rng.index(17));
        for (int y = y0; y < std::min(h, y0 + rh); ++y)
          for (int x = x0; x < std::min(w, x0 + rw); ++x) image[std::size_t(y) * w + x] = 1.0f;
      }
    } else {
      for (auto& v : image) v = float(rng.uniform());
    }
    std::vector<float> action(action_dim), text(text_dim);
    for (auto& v : action) v = float(rng.uniform(-0.5, 0.5));
    for (auto& v : text) v = float(rng.uniform(-1, 1));
    d.add(image, action, text);
  }
  return d;
}

std::span<const float> image_of(const Dataset& d, std::size_t i) {
  const std::size_t size = std::size_t(d.channels) * d.height * d.width;
  return {d.images.data() + i * size, size};
}

std::span<const float> text_of(const Dataset& d, std::size_t i) {
  return {d.text.data() + i * std::size_t(d.text_dim), std::size_t(d.text_dim)};
}

// mean Euclidean distance between the policy's actions and the demonstrated ones, in raw units
double mean_action_error(const Policy& p, const Dataset& d) {
  double sum = 0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    const auto a = p.act(image_of(d, i), text_of(d, i));
    double sq = 0;
    for (int j = 0; j < d.action_dim; ++j) sq += std::pow(a[j] - d.actions[i * d.action_dim + j], 2);
    sum += std::sqrt(sq);
  }
  return sum / double(d.size());
}

TrainSettings quick(int epochs) {
  TrainSettings s;
  s.epochs = epochs;
  return s;
}

}  // namespace

TEST_CASE("the hand-written backward pass matches libtorch autograd") {
  // mask, RGB, GCBC: the same batch through both, gradients compared tensor by tensor
  for (auto [channels, text_dim] : {std::pair{1, 0}, std::pair{3, 0}, std::pair{3, 16}}) {
    CAPTURE(channels, text_dim);
    const auto data = synthetic(10, channels, text_dim, 5, 6);
    plga::policy::internal::Architecture arch;
    arch.channels = channels;
    arch.action_dim = 6;
    arch.text_dim = text_dim;
    plga::policy::internal::Weights w(arch);
    w.initialise(plga::Rng(3));
    const auto ref =
        plga::policy::internal::reference_step(w, data.images.data(), data.text.data(), data.actions.data(), 10);

    auto ws = plga::policy::internal::make_workspace(arch, 10);
    const auto x = plga::policy::internal::to_channels_last(data.images.data(), 10, channels, 36, 72);
    std::vector<float> out(60), grad_out(60);
    plga::policy::internal::forward(w, *ws, x.data(), data.text.data(), out.data(), true);
    const double loss =
        plga::policy::internal::loss_and_gradient(out.data(), data.actions.data(), 10, 6, grad_out.data());
    const auto grads = plga::policy::internal::backward(w, *ws, grad_out.data());
    REQUIRE(loss == Approx(ref.loss).epsilon(1e-5));

    std::size_t pos = 0;
    for (std::size_t i = 0; i < w.params.size(); ++i) {
      const auto& p = w.params[i];
      CAPTURE(p.name);
      // torch's layout of the manual gradient (conv weights are stored (O, kH, kW, I))
      std::vector<float> mine(p.size());
      if (p.kind == plga::policy::internal::Kind::conv_weight) {
        const int o = p.shape[0], ci = p.shape[1], k = p.shape[2];
        for (int a = 0; a < o; ++a)
          for (int c = 0; c < ci; ++c)
            for (int y = 0; y < k; ++y)
              for (int xx = 0; xx < k; ++xx)
                mine[((std::size_t(a) * ci + c) * k + y) * k + xx] =
                    grads[i][((std::size_t(a) * k + y) * k + xx) * ci + c];
      } else {
        std::copy_n(grads[i], p.size(), mine.begin());
      }
      double scale = 1e-6, worst = 0;
      for (std::size_t j = 0; j < p.size(); ++j) scale = std::max(scale, double(std::abs(ref.gradients[pos + j])));
      for (std::size_t j = 0; j < p.size(); ++j)
        worst = std::max(worst, double(std::abs(mine[j] - ref.gradients[pos + j])));
      CHECK(worst / scale < 2e-4);
      pos += p.size();
    }
    // running statistics updated the same way
    std::vector<float> running(w.canonical());
    running.erase(running.begin(), running.begin() + long(w.parameter_count()));
    REQUIRE(running.size() == ref.running.size());
    for (std::size_t j = 0; j < running.size(); ++j)
      CHECK(running[j] == Approx(ref.running[j]).epsilon(1e-4).margin(1e-6));
    // and inference with them
    auto eval_ws = plga::policy::internal::make_workspace(arch, 10, false);
    plga::policy::internal::forward_eval(w, *eval_ws, x.data(), data.text.data(), out.data());
    for (std::size_t j = 0; j < out.size(); ++j) CHECK(out[j] == Approx(ref.eval_output[j]).epsilon(1e-4).margin(1e-5));
  }
}

// one test case per process start (libtorch takes about 0.8 s to initialise), sections inside
TEST_CASE("training is deterministic in the seed") {
  SECTION("the same seed gives bit-identical weights and actions, another seed other weights") {
    const auto data = synthetic(20);
    const auto a = Policy::train(data, quick(30), 7);
    const auto b = Policy::train(data, quick(30), 7);
    const auto c = Policy::train(data, quick(30), 8);
    REQUIRE(a.weights_sha256().size() == 64);
    REQUIRE(a.weights_sha256() == b.weights_sha256());
    REQUIRE(a.weights_sha256() != c.weights_sha256());
    for (std::size_t i = 0; i < 3; ++i) REQUIRE(a.act(image_of(data, i)) == b.act(image_of(data, i)));
    REQUIRE(a.act(image_of(data, 0)) == a.act(image_of(data, 0)));
    // the initial weights differ by seed too
    REQUIRE(Policy::train(data, quick(0), 7).weights_sha256() != Policy::train(data, quick(0), 8).weights_sha256());
  }
  SECTION("policies trained at once in threads of one process equal those trained alone") {
    const auto data = synthetic(20, 3, 8);
    const auto alone = Policy::train(data, quick(20), 11);
    std::string hashes[2];
    std::vector<float> actions[2];
    auto work = [&](int i) {
      hashes[i] = Policy::train(data, quick(20), 11).weights_sha256();
      actions[i] = alone.act(image_of(data, 3), text_of(data, 3));  // act() on one policy from two threads
    };
    std::thread t0(work, 0), t1(work, 1);
    t0.join();
    t1.join();
    REQUIRE(hashes[0] == alone.weights_sha256());
    REQUIRE(hashes[1] == alone.weights_sha256());
    REQUIRE(actions[0] == alone.act(image_of(data, 3), text_of(data, 3)));
    REQUIRE(actions[1] == actions[0]);
  }
  SECTION("two intra-op threads are deterministic too") {
    const auto data = synthetic(20);
    auto settings = quick(20);
    settings.threads = 2;
    REQUIRE(Policy::train(data, settings, 5).weights_sha256() == Policy::train(data, settings, 5).weights_sha256());
  }
}

TEST_CASE("750 epochs reproduce 20 distinct demonstrations, an untrained network does not") {
  const auto data = synthetic(20);
  // spread of the targets: mean distance to their mean
  std::vector<double> mean(12, 0.0);
  for (std::size_t i = 0; i < 20; ++i)
    for (int j = 0; j < 12; ++j) mean[j] += data.actions[i * 12 + j] / 20.0;
  double spread = 0;
  for (std::size_t i = 0; i < 20; ++i) {
    double sq = 0;
    for (int j = 0; j < 12; ++j) sq += std::pow(data.actions[i * 12 + j] - mean[j], 2);
    spread += std::sqrt(sq) / 20.0;
  }
  TrainReport report;
  const auto trained = Policy::train(data, TrainSettings{}, 1, &report);
  REQUIRE(report.steps == 1500);
  REQUIRE(report.samples == 15000);
  REQUIRE(report.epoch_loss.size() == 750);
  REQUIRE(report.final_loss < 0.5 * report.epoch_loss.front());
  const double trained_error = mean_action_error(trained, data);
  const double untrained_error = mean_action_error(Policy::train(data, quick(0), 1), data);
  CAPTURE(spread, trained_error, untrained_error, report.final_loss, report.seconds);
  REQUIRE(trained_error < 0.15 * spread);
  REQUIRE(untrained_error > 0.5 * spread);
}

TEST_CASE("bad input is a UserError naming the field or the file") {
  SECTION("a saved policy loads back identical, a corrupt file is a UserError naming it") {
    const auto dir = plga::test::temp_dir("policy-io");
    const auto data = synthetic(20, 3, 8);
    const auto p = Policy::train(data, quick(10), 4);
    const auto file = dir / "gcbc.policy";
    p.save(file);
    const auto q = Policy::load(file);
    REQUIRE(q.weights_sha256() == p.weights_sha256());
    REQUIRE(q.channels() == 3);
    REQUIRE(q.text_dim() == 8);
    REQUIRE(q.action_dim() == 12);
    REQUIRE(q.parameter_count() == p.parameter_count());
    for (std::size_t i = 0; i < 3; ++i)
      REQUIRE(q.act(image_of(data, i), text_of(data, i)) == p.act(image_of(data, i), text_of(data, i)));

    const std::string bytes = plga::test::read_file(file);
    auto expect_error = [&](const std::string& content, const std::string& fragment) {
      const auto bad = dir / "bad.policy";
      plga::test::write_file(bad, content);
      try {
        Policy::load(bad);
        FAIL("loaded a bad file");
      } catch (const UserError& e) {
        const std::string what = e.what();
        CAPTURE(what);
        CHECK(what.find(bad.string()) != std::string::npos);
        CHECK(what.find(fragment) != std::string::npos);
      }
    };
    expect_error("hello", "not a policy file");
    expect_error(bytes.substr(0, bytes.size() - 4), "truncated");
    std::string flipped = bytes;
    flipped[flipped.size() - 3] ^= 0x40;
    expect_error(flipped, "checksum");
    std::string other_arch = bytes;
    other_arch.replace(other_arch.find("\"text_dim\":8"), 12, "\"text_dim\":9");
    expect_error(other_arch, "tensor");
    REQUIRE_THROWS_WITH(Policy::load(dir / "missing.policy"), Catch::Contains("missing.policy"));
  }
  SECTION("an inconsistent data set or setting names the field") {
    auto message = [](const auto& f) {
      try {
        f();
      } catch (const UserError& e) {
        return std::string(e.what());
      }
      return std::string("no error");
    };
    auto d = synthetic(4);
    auto images = d;
    images.images.pop_back();
    CHECK_THAT(message([&] { images.validate(); }), Catch::Contains("'images'"));
    auto actions = d;
    actions.actions.pop_back();
    CHECK_THAT(message([&] { actions.validate(); }), Catch::Contains("'actions'"));
    auto text = d;
    text.text.assign(10, 0.0f);
    CHECK_THAT(message([&] { text.validate(); }), Catch::Contains("'text'"));
    auto range = d;
    range.images[5] = 255.0f;
    CHECK_THAT(message([&] { range.validate(); }), Catch::Contains("outside [0, 1]"));
    auto small = d;
    small.height = 20;
    CHECK_THAT(message([&] { small.validate(); }), Catch::Contains("'height'"));
    CHECK_THAT(message([&] { Dataset{}.validate(); }), Catch::Contains("'actions' is empty"));
    TrainSettings s;
    s.batch = 0;
    CHECK_THAT(message([&] { Policy::train(d, s, 0); }), Catch::Contains("'batch'"));
    s = {};
    s.learning_rate = -1;
    CHECK_THAT(message([&] { Policy::train(d, s, 0); }), Catch::Contains("'learning_rate'"));
    const auto p = Policy::train(d, quick(0), 0);
    CHECK_THAT(message([&] { p.act(std::vector<float>(10)); }), Catch::Contains("'image'"));
  }
}

TEST_CASE("GCBC reads the command") {
  SECTION("encode_text gives unit vectors that tell commands apart") {
    const auto a = plga::policy::encode_text("bring me a tomato");
    const auto b = plga::policy::encode_text("put down the pan");
    REQUIRE(a.size() == 100);
    double norm = 0, diff = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      norm += double(a[i]) * a[i];
      diff += std::abs(a[i] - b[i]);
    }
    REQUIRE(norm == Approx(1.0).epsilon(1e-5));
    REQUIRE(diff > 0.1);
    REQUIRE_THROWS_WITH(plga::policy::encode_text("zzqx qqzx"), Catch::Contains("zzqx qqzx"));
  }
  SECTION("a GCBC policy's action depends on the command") {
    auto data = synthetic(20, 3, 100);
    // two commands, each its own targets: the text must carry the difference
    const auto fetch = plga::policy::encode_text("bring me a tomato");
    const auto sweep = plga::policy::encode_text("sweep the dust into the bin");
    for (std::size_t i = 0; i < 20; ++i)
      std::copy(i % 2 ? fetch.begin() : sweep.begin(), i % 2 ? fetch.end() : sweep.end(),
                data.text.begin() + long(i * 100));
    const auto p = Policy::train(data, quick(60), 2);
    REQUIRE(p.text_dim() == 100);
    const auto with_fetch = p.act(image_of(data, 0), fetch);
    const auto with_sweep = p.act(image_of(data, 0), sweep);
    double diff = 0;
    for (int j = 0; j < 12; ++j) diff += std::abs(with_fetch[j] - with_sweep[j]);
    REQUIRE(diff > 1e-3);
    // a batch gives the rows act() gives
    std::vector<float> texts(fetch);
    texts.insert(texts.end(), sweep.begin(), sweep.end());
    std::vector<float> images(image_of(data, 0).begin(), image_of(data, 0).end());
    images.insert(images.end(), images.begin(), images.end());
    const auto both = p.act_batch(images, texts, 2);
    for (int j = 0; j < 12; ++j) {
      CHECK(both[j] == Approx(with_fetch[j]).margin(1e-5));
      CHECK(both[12 + j] == Approx(with_sweep[j]).margin(1e-5));
    }
  }
}

TEST_CASE("the training cache loads the network an identical training made, and trains anything else") {
  const auto dir = plga::test::temp_dir("training-cache") / "policies";
  const plga::policy::TrainingCache cache(dir);
  const auto data = synthetic(20);
  TrainReport fresh, first, again;
  const auto direct = Policy::train(data, quick(15), 7, &fresh);
  bool reused = true;
  const auto p = cache.train(data, quick(15), 7, &first, &reused);
  REQUIRE_FALSE(reused);  // nothing kept yet: trained, and kept
  REQUIRE(p.weights_sha256() == direct.weights_sha256());
  const auto q = cache.train(data, quick(15), 7, &again, &reused);
  REQUIRE(reused);
  REQUIRE(q.weights_sha256() == direct.weights_sha256());
  REQUIRE(again.steps == fresh.steps);
  REQUIRE(again.samples == fresh.samples);
  REQUIRE(again.final_loss == fresh.final_loss);
  REQUIRE(again.epoch_loss == fresh.epoch_loss);
  REQUIRE(q.act(image_of(data, 3)) == direct.act(image_of(data, 3)));

  SECTION("another seed, setting or sample is another network") {
    auto other = data;
    other.images[100] = 1.0f - other.images[100];
    for (const auto& [d, epochs, seed] : {std::tuple{data, 15, 8}, std::tuple{data, 16, 7}, std::tuple{other, 15, 7}}) {
      cache.train(d, quick(epochs), std::uint64_t(seed), nullptr, &reused);
      CHECK_FALSE(reused);
    }
    REQUIRE(plga::policy::training_key(data, quick(15), 7) != plga::policy::training_key(other, quick(15), 7));
  }
  SECTION("an entry that does not read back is trained again and replaced") {
    const auto key = plga::policy::training_key(data, quick(15), 7);
    plga::test::write_file(dir / (key + ".policy"), "edited");
    const auto r = cache.train(data, quick(15), 7, nullptr, &reused);
    REQUIRE_FALSE(reused);
    REQUIRE(r.weights_sha256() == direct.weights_sha256());
    cache.train(data, quick(15), 7, nullptr, &reused);
    REQUIRE(reused);
  }
}
