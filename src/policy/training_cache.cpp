#include "policy/training_cache.hpp"

#include <bit>
#include <iostream>
#include <nlohmann/json.hpp>

#include "core/hash.hpp"
#include "core/io.hpp"
#include "core/json.hpp"

namespace plga::policy {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kFormat = "plga-training-cache 1";

void append(std::string& out, const std::vector<float>& values) {
  out += std::to_string(values.size()) + ":";
  out.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(float));
}

nlohmann::json report_json(const TrainReport& r) {
  return {{"steps", r.steps}, {"samples", r.samples}, {"final_loss", r.final_loss}, {"epoch_loss", r.epoch_loss}};
}

TrainReport report_from(const nlohmann::json& j) {
  TrainReport r;
  r.steps = j.at("steps").get<int>();
  r.samples = j.at("samples").get<std::int64_t>();
  r.final_loss = j.at("final_loss").get<double>();
  r.epoch_loss = j.at("epoch_loss").get<std::vector<double>>();
  return r;
}

}  // namespace

std::string training_key(const Dataset& data, const TrainSettings& settings, std::uint64_t seed) {
  static_assert(std::endian::native == std::endian::little, "cache keys hash floats as little-endian bytes");
  std::string bytes(kFormat);
  for (const auto& v : {std::to_string(data.channels), std::to_string(data.height), std::to_string(data.width),
                        std::to_string(data.action_dim), std::to_string(data.text_dim), std::to_string(data.epoch_size),
                        std::to_string(settings.epochs), std::to_string(settings.batch),
                        std::to_string(std::bit_cast<std::uint64_t>(settings.learning_rate)),
                        std::to_string(settings.threads), std::to_string(seed), plga::cpu_family()})
    bytes += "|" + v;
  bytes += "|";
  append(bytes, data.images);
  append(bytes, data.text);
  append(bytes, data.actions);
  return sha256_hex(bytes);
}

TrainingCache::TrainingCache(fs::path dir) : dir_(std::move(dir)) {}

Policy TrainingCache::train(const Dataset& data, const TrainSettings& settings, std::uint64_t seed, TrainReport* report,
                            bool* reused) const {
  const std::string key = training_key(data, settings, seed);
  const fs::path weights = dir_ / (key + ".policy"), facts = dir_ / (key + ".json");
  *reused = false;
  if (fs::exists(facts)) {
    try {
      TrainReport r = report_from(read_json_file(facts, "training report"));
      Policy p = Policy::load(weights);
      if (report) *report = std::move(r);
      *reused = true;
      return p;
    } catch (const std::exception& e) {  // not whole: train again and replace it
      std::cerr << "plga-bench: training cache entry " << facts.string() << " does not read back (" << e.what()
                << "); training again" << std::endl;
    }
  }
  TrainReport r;
  Policy p = Policy::train(data, settings, seed, &r);
  try {
    ensure_output_dir(dir_);
    p.save(weights);
    write_json_atomic(facts, report_json(r));  // last: its presence means the entry is complete
  } catch (const std::exception& e) {          // a full disk costs a later item the training, nothing else
    std::cerr << "plga-bench: could not keep the trained policy in " << dir_.string() << ": " << e.what() << std::endl;
  }
  if (report) *report = std::move(r);
  return p;
}

}  // namespace plga::policy
