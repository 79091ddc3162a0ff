// Policy files: a magic line, one line of JSON (architecture, tensor names and shapes, payload checksum),
// then the float32 little-endian payload: action mean and std, then the canonical weights.
#include <bit>
#include <cstring>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/hash.hpp"
#include "core/io.hpp"
#include "core/json.hpp"
#include "policy/impl.hpp"

namespace plga::policy {
namespace {

static_assert(std::endian::native == std::endian::little, "policy files and hashes assume a little-endian host");

constexpr std::string_view kMagic = "PLGA-POLICY 1\n";

std::string_view bytes_of(const std::vector<float>& v) {
  return {reinterpret_cast<const char*>(v.data()), v.size() * sizeof(float)};
}

}  // namespace

std::string Policy::weights_sha256() const { return sha256_hex(bytes_of(impl_->weights.canonical())); }

void Policy::save(const std::filesystem::path& file) const {
  const auto& w = impl_->weights;
  const auto& z = impl_->normaliser;
  std::vector<float> payload(z.mean);
  payload.insert(payload.end(), z.std.begin(), z.std.end());
  const auto weights = w.canonical();
  payload.insert(payload.end(), weights.begin(), weights.end());
  nlohmann::json tensors = nlohmann::json::array();
  tensors.push_back({{"name", "action_mean"}, {"shape", {w.arch.action_dim}}});
  tensors.push_back({{"name", "action_std"}, {"shape", {w.arch.action_dim}}});
  for (const auto& [name, shape] : w.canonical_layout()) tensors.push_back({{"name", name}, {"shape", shape}});
  const nlohmann::json header = {
      {"format", "plga-policy"}, {"channels", w.arch.channels},      {"height", w.arch.height},
      {"width", w.arch.width},   {"action_dim", w.arch.action_dim},  {"text_dim", w.arch.text_dim},
      {"tensors", tensors},      {"payload_floats", payload.size()}, {"payload_sha256", sha256_hex(bytes_of(payload))}};
  std::string bytes(kMagic);
  bytes += header.dump() + "\n";
  bytes += bytes_of(payload);
  write_file_atomic(file, bytes);
}

Policy Policy::load(const std::filesystem::path& file) {
  const std::string name = file.string();
  const std::string bytes = read_text_file(file, "policy file");
  auto bad = [&](const std::string& why) { return UserError("policy file '" + name + "': " + why); };
  if (bytes.compare(0, kMagic.size(), kMagic) != 0) throw bad("not a policy file (no 'PLGA-POLICY 1' first line)");
  const std::size_t eol = bytes.find('\n', kMagic.size());
  if (eol == std::string::npos) throw bad("truncated header");
  if (json_too_deep_at(std::string_view(bytes).substr(kMagic.size(), eol - kMagic.size())) != std::string::npos)
    throw bad("header: " + json_too_deep_message());  // the tensor list is dumped into messages below
  nlohmann::json header;
  internal::Architecture arch;
  std::size_t floats = 0;
  std::string checksum;
  try {
    header = nlohmann::json::parse(bytes.substr(kMagic.size(), eol - kMagic.size()));
    if (header.at("format").get<std::string>() != "plga-policy") throw bad("unknown format");
    arch.channels = header.at("channels").get<int>();
    arch.height = header.at("height").get<int>();
    arch.width = header.at("width").get<int>();
    arch.action_dim = header.at("action_dim").get<int>();
    arch.text_dim = header.at("text_dim").get<int>();
    floats = header.at("payload_floats").get<std::size_t>();
    checksum = header.at("payload_sha256").get<std::string>();
  } catch (const nlohmann::json::exception& e) {
    throw bad(std::string("corrupt header: ") + e.what());
  }
  try {
    arch.validate();
  } catch (const UserError& e) {
    throw bad(e.what());
  }
  Impl impl{internal::Weights(arch), {}};
  auto& w = impl.weights;
  // the tensors listed must be exactly the ones this architecture has
  std::vector<std::pair<std::string, std::vector<int>>> expected = {{"action_mean", {arch.action_dim}},
                                                                    {"action_std", {arch.action_dim}}};
  for (auto& t : w.canonical_layout()) expected.push_back(std::move(t));
  try {
    const auto& listed = header.at("tensors");
    if (!listed.is_array() || listed.size() != expected.size())
      throw bad("lists " + std::to_string(listed.size()) + " tensors, this architecture has " +
                std::to_string(expected.size()));
    for (std::size_t i = 0; i < expected.size(); ++i)
      if (listed[i].at("name").get<std::string>() != expected[i].first ||
          listed[i].at("shape").get<std::vector<int>>() != expected[i].second)
        throw bad("tensor " + std::to_string(i) + " is '" + listed[i].at("name").get<std::string>() + "' " +
                  listed[i].at("shape").dump() + ", expected '" + expected[i].first + "' " +
                  nlohmann::json(expected[i].second).dump());
  } catch (const nlohmann::json::exception& e) {
    throw bad(std::string("corrupt tensor list: ") + e.what());
  }
  const std::size_t want = 2 * std::size_t(arch.action_dim) + w.parameter_count() + w.running.size();
  if (floats != want)
    throw bad("payload of " + std::to_string(floats) + " floats, the architecture needs " + std::to_string(want));
  const std::size_t have = bytes.size() - eol - 1;
  if (have != floats * sizeof(float))
    throw bad("payload is " + std::to_string(have) + " bytes, expected " + std::to_string(floats * sizeof(float)) +
              " (truncated or padded)");
  std::vector<float> payload(floats);
  std::memcpy(payload.data(), bytes.data() + eol + 1, have);
  if (sha256_hex(bytes_of(payload)) != checksum) throw bad("payload checksum mismatch (corrupt file)");
  const auto a = std::size_t(arch.action_dim);
  impl.normaliser.mean.assign(payload.begin(), payload.begin() + long(a));
  impl.normaliser.std.assign(payload.begin() + long(a), payload.begin() + long(2 * a));
  w.set_canonical(std::vector<float>(payload.begin() + long(2 * a), payload.end()));
  return Policy(std::make_shared<const Impl>(std::move(impl)));
}

}  // namespace plga::policy
