#include "lm/embeddings.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/hash.hpp"
#include "core/io.hpp"

namespace plga::lm {
namespace {

constexpr char kMagic[8] = {'P', 'L', 'G', 'A', 'E', 'M', 'B', '1'};

bool alphabetic(const std::string& w) {
  if (w.empty() || w.size() > 40) return false;
  for (char c : w)
    if (c < 'a' || c > 'z') return false;
  return true;
}

// streams the "vectors" object of wink's JSON: {"word": [d1 .. d100, l2norm, index], ...}
struct VectorReader : nlohmann::json_sax<nlohmann::json> {
  std::size_t max_words;
  int dims = 100;
  int depth = 0;
  bool in_vectors = false;
  std::string last_key, word;
  std::vector<double> current;
  std::vector<std::pair<long, std::string>> order;  // (frequency index, word)
  std::unordered_map<std::string, std::vector<float>> kept;

  explicit VectorReader(std::size_t max) : max_words(max) {}
  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t v) override { return number(double(v)); }
  bool number_unsigned(number_unsigned_t v) override { return number(double(v)); }
  bool number_float(number_float_t v, const string_t&) override { return number(v); }
  bool number(double v) {
    if (in_vectors && depth == 3)
      current.push_back(v);
    else if (depth == 1 && last_key == "dimensions")
      dims = int(v);
    return true;
  }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override {
    ++depth;
    if (depth == 2 && last_key == "vectors") in_vectors = true;
    return true;
  }
  bool end_object() override {
    if (depth == 2) in_vectors = false;
    --depth;
    return true;
  }
  bool start_array(std::size_t) override {
    ++depth;
    if (in_vectors && depth == 3) {
      word = last_key;
      current.clear();
    }
    return true;
  }
  bool end_array() override {
    if (in_vectors && depth == 3 && alphabetic(word) && current.size() >= std::size_t(dims) + 2) {
      const long rank = long(current[std::size_t(dims) + 1]);
      std::vector<float> v(current.begin(), current.begin() + dims);
      double norm = 0;
      for (float x : v) norm += double(x) * x;
      norm = std::sqrt(norm);
      if (norm > 0) {
        for (float& x : v) x = float(x / norm);
        order.emplace_back(rank, word);
        kept.emplace(word, std::move(v));
      }
    }
    --depth;
    return true;
  }
  bool key(string_t& k) override {
    last_key = k;
    return true;
  }
  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& e) override {
    throw UserError("embeddings JSON is malformed at byte " + std::to_string(position) + ": " + e.what());
  }
};

}  // namespace

std::size_t convert_wink_embeddings(const std::filesystem::path& json, const std::filesystem::path& out,
                                    std::size_t max_words) {
  std::ifstream in(json, std::ios::binary);
  if (!in) throw UserError("embeddings JSON '" + json.string() + "' cannot be read (scripts/setup.sh fetches it)");
  VectorReader reader(max_words);
  nlohmann::json::sax_parse(in, &reader);
  std::sort(reader.order.begin(), reader.order.end());
  if (reader.order.size() > max_words) reader.order.resize(max_words);
  if (reader.order.empty()) throw UserError("embeddings JSON '" + json.string() + "' holds no word vectors");

  // header, words (length-prefixed), then the float32 values, all little-endian as on x86-64
  std::string bytes(kMagic, sizeof(kMagic));
  auto put32 = [&](std::uint32_t v) { bytes.append(reinterpret_cast<const char*>(&v), 4); };
  put32(static_cast<std::uint32_t>(reader.order.size()));
  put32(static_cast<std::uint32_t>(reader.dims));
  for (const auto& [rank, w] : reader.order) {
    bytes += static_cast<char>(w.size());
    bytes += w;
  }
  for (const auto& [rank, w] : reader.order) {
    const auto& v = reader.kept.at(w);
    bytes.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(float));
  }
  write_file_atomic(out, bytes);
  write_file_atomic(out.string() + ".sha256", sha256_hex(bytes) + "\n");
  return reader.order.size();
}

Embeddings Embeddings::load(const std::filesystem::path& file) {
  const std::string rebuild = " (run scripts/build.sh, which runs `plga-bench data prepare`)";
  if (!path_exists(file, "embeddings", "a file made by plga-bench data prepare"))
    throw UserError("embeddings '" + file.string() + "' are missing" + rebuild);
  const std::string bytes = read_text_file(file, "embeddings");
  const std::string sum =
      path_exists(file.string() + ".sha256", "embeddings checksum", "a file made by plga-bench data prepare")
          ? read_text_file(file.string() + ".sha256", "embeddings checksum", 4096)
          : std::string();
  const std::string expected = sum.substr(0, sum.find_first_of(" \n"));
  if (expected.empty() || expected != sha256_hex(bytes))
    throw UserError("embeddings '" + file.string() + "' do not match their checksum" + rebuild);
  const auto damaged = [&](const std::string& why) {
    return UserError("embeddings '" + file.string() + "' are not a plga embeddings file: " + why + rebuild);
  };
  if (bytes.size() < 16 || std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0) throw damaged("no header");

  Embeddings e;
  std::uint32_t count = 0, dims = 0;
  std::memcpy(&count, bytes.data() + 8, 4);
  std::memcpy(&dims, bytes.data() + 12, 4);
  if (dims == 0 || dims > 4096) throw damaged(std::to_string(dims) + " dimensions (1 to 4096 allowed)");
  e.dims_ = static_cast<int>(dims);
  std::size_t at = 16;
  for (std::uint32_t i = 0; i < count; ++i) {
    if (at >= bytes.size()) throw damaged("the word list is cut short");
    const std::size_t length = static_cast<unsigned char>(bytes[at++]);
    if (length == 0 || at + length > bytes.size()) throw damaged("the word list is cut short");
    e.words_.push_back(bytes.substr(at, length));
    if (!e.index_.emplace(e.words_.back(), i).second) throw damaged("'" + e.words_.back() + "' is listed twice");
    at += length;
  }
  if (bytes.size() - at != std::size_t(count) * dims * sizeof(float))
    throw damaged("the values do not fit " + std::to_string(count) + " words of " + std::to_string(dims) + " numbers");
  e.values_.resize(std::size_t(count) * dims);
  std::memcpy(e.values_.data(), bytes.data() + at, e.values_.size() * sizeof(float));
  for (float v : e.values_)
    if (!std::isfinite(v)) throw damaged("a value is not a finite number");
  return e;
}

std::filesystem::path Embeddings::standard_path() { return data_dir() / "glove-100d.bin"; }

const Embeddings& Embeddings::standard() {
  static const Embeddings e = load(standard_path());
  return e;
}

const float* Embeddings::vector(std::string_view word) const {
  const auto it = index_.find(std::string(word));
  return it == index_.end() ? nullptr : values_.data() + std::size_t(it->second) * dims_;
}

std::vector<float> Embeddings::phrase(std::string_view text) const {
  std::vector<float> sum(dims_, 0.0f);
  int known = 0;
  std::string word;
  auto flush = [&] {
    if (const float* v = vector(word)) {
      for (int i = 0; i < dims_; ++i) sum[i] += v[i];
      ++known;
    }
    word.clear();
  };
  for (char c : text) {
    if (std::isalpha(static_cast<unsigned char>(c)))
      word += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    else
      flush();
  }
  flush();
  if (!known) return {};
  double norm = 0;
  for (float x : sum) norm += double(x) * x;
  for (float& x : sum) x = float(x / std::sqrt(norm));
  return sum;
}

std::optional<double> Embeddings::similarity(std::string_view a, std::string_view b) const {
  const auto va = phrase(a), vb = phrase(b);
  if (va.empty() || vb.empty()) return std::nullopt;
  double dot = 0;
  for (int i = 0; i < dims_; ++i) dot += double(va[i]) * vb[i];
  return dot;
}

}  // namespace plga::lm
