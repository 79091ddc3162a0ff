#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "policy/network.hpp"
#include "policy/policy.hpp"

// The network's parameters: the architecture's shapes, the weights and their initialisation, the canonical
// (torch) layout of the weight file, and the action normaliser. network.cpp computes with them.
namespace plga::policy::internal {
namespace {

constexpr int kConvOut[3] = {32, 64, 32};
constexpr int kKernel[3] = {8, 4, 3};
constexpr int kStride[3] = {4, 2, 1};

std::size_t product(const std::vector<int>& shape) {
  std::size_t n = 1;
  for (int d : shape) n *= static_cast<std::size_t>(d);
  return n;
}

// orthogonal rows or columns (whichever are fewer) by Gram-Schmidt of a Gaussian matrix, in double; the
// positive diagonal of R is torch's sign convention, so this draws from the same distribution as
// torch.nn.init.orthogonal_
void orthogonal(Rng& rng, int rows, int cols, float* out) {
  const bool wide = rows < cols;
  const int m = wide ? cols : rows, n = wide ? rows : cols;  // m x n, m >= n, orthonormal columns
  std::vector<double> a(std::size_t(m) * n);
  for (std::size_t i = 0; i < a.size(); i += 2) {
    // Box-Muller, two normals per pair of uniforms
    const double u1 = 1.0 - rng.uniform(), u2 = rng.uniform();
    const double radius = std::sqrt(-2.0 * std::log(u1));
    a[i] = radius * std::cos(2 * std::numbers::pi * u2);
    if (i + 1 < a.size()) a[i + 1] = radius * std::sin(2 * std::numbers::pi * u2);
  }
  auto col = [&](int j, int i) -> double& { return a[std::size_t(i) * n + j]; };  // element i of column j
  for (int j = 0; j < n; ++j) {
    for (int pass = 0; pass < 2; ++pass)  // re-orthogonalise once: "twice is enough"
      for (int k = 0; k < j; ++k) {
        double d = 0;
        for (int i = 0; i < m; ++i) d += col(k, i) * col(j, i);
        for (int i = 0; i < m; ++i) col(j, i) -= d * col(k, i);
      }
    double norm = 0;
    for (int i = 0; i < m; ++i) norm += col(j, i) * col(j, i);
    norm = std::sqrt(norm);
    PLGA_CHECK(norm > 1e-12, "degenerate Gaussian matrix in orthogonal initialisation");
    for (int i = 0; i < m; ++i) col(j, i) /= norm;
  }
  // out is (rows, cols): column j of the tall matrix is row j when wide
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) out[std::size_t(r) * cols + c] = float(wide ? col(r, c) : col(c, r));
}

}  // namespace

std::size_t ParamSpec::size() const { return product(shape); }

void Architecture::validate() const {
  auto positive = [](int v, const char* field) {
    if (v <= 0)
      throw UserError(std::string("policy: field '") + field + "' must be positive, got " + std::to_string(v));
  };
  positive(channels, "channels");
  positive(height, "height");
  positive(width, "width");
  positive(action_dim, "action_dim");
  if (text_dim < 0)
    throw UserError("policy: field 'text_dim' must be 0 (no language) or positive, got " + std::to_string(text_dim));
  auto at_most = [](int v, int limit, const char* field) {
    if (v > limit)
      throw UserError(std::string("policy: field '") + field + "' is " + std::to_string(v) + ", at most " +
                      std::to_string(limit));
  };
  at_most(channels, 16, "channels");
  at_most(height, 2048, "height");
  at_most(width, 2048, "width");
  at_most(action_dim, 1024, "action_dim");
  at_most(text_dim, 4096, "text_dim");
  if (height < 36 || width < 36)
    throw UserError(
        "policy: images of " + std::to_string(height) + " x " + std::to_string(width) +
        " are too small for the CNN (fields 'height' and 'width' must be at least 36; the paper uses 36 x 72)");
}

ConvGeometry Architecture::conv(int layer, int batch) const {
  ConvGeometry g;
  g.batch = batch;
  g.in_channels = layer == 0 ? channels : kConvOut[layer - 1];
  g.height = height;
  g.width = width;
  for (int l = 0; l < layer; ++l) {
    g.height = (g.height - kKernel[l]) / kStride[l] + 1;
    g.width = (g.width - kKernel[l]) / kStride[l] + 1;
  }
  g.out_channels = kConvOut[layer];
  g.kernel = kKernel[layer];
  g.stride = kStride[layer];
  return g;
}

int Architecture::features() const {
  const auto g = conv(2, 1);
  return g.out_channels * g.out_height() * g.out_width();
}

Weights::Weights(const Architecture& a) : arch(a) {
  arch.validate();
  auto add = [&](std::string name, Kind kind, std::vector<int> shape) {
    params.push_back({std::move(name), kind, std::move(shape), 0});
  };
  const char* conv_names[3] = {"conv.0", "conv.3", "conv.6"};
  const char* bn_names[3] = {"conv.2", "conv.5", "conv.8"};
  for (int l = 0; l < 3; ++l) {
    const auto g = arch.conv(l, 1);
    add(std::string(conv_names[l]) + ".weight", Kind::conv_weight, {g.out_channels, g.in_channels, g.kernel, g.kernel});
    add(std::string(conv_names[l]) + ".bias", Kind::conv_bias, {g.out_channels});
    add(std::string(bn_names[l]) + ".weight", Kind::bn_scale, {g.out_channels});
    add(std::string(bn_names[l]) + ".bias", Kind::bn_shift, {g.out_channels});
  }
  const int f = arch.features(), h = Architecture::hidden;
  if (!arch.gcbc()) {
    add("fc.weight", Kind::linear_weight, {arch.action_dim, f});
    add("fc.bias", Kind::linear_bias, {arch.action_dim});
  } else {
    add("img_fc.weight", Kind::linear_weight, {h, f});
    add("img_fc.bias", Kind::linear_bias, {h});
    add("head.0.weight", Kind::linear_weight, {h, h + arch.text_dim});
    add("head.0.bias", Kind::linear_bias, {h});
    add("head.2.weight", Kind::linear_weight, {arch.action_dim, h});
    add("head.2.bias", Kind::linear_bias, {arch.action_dim});
  }
  // 16-float (64-byte) aligned segments, as oneDNN likes its weights
  std::size_t offset = 0;
  for (auto& p : params) {
    p.offset = offset;
    offset += (p.size() + 15) / 16 * 16;
  }
  store.assign(offset, 0.0f);
  running.assign(2 * std::size_t(kConvOut[0] + kConvOut[1] + kConvOut[2]), 0.0f);
}

std::size_t Weights::parameter_count() const {
  std::size_t n = 0;
  for (const auto& p : params) n += p.size();
  return n;
}

void Weights::initialise(const Rng& rng) {
  std::fill(store.begin(), store.end(), 0.0f);
  for (std::size_t i = 0; i < params.size(); ++i) {
    const auto& p = params[i];
    Rng r = rng.fork(p.name);  // one stream per tensor: changing one layer leaves the others' draws alone
    float* dst = at(i);
    switch (p.kind) {
      case Kind::conv_weight:
      case Kind::conv_bias: {
        // torch's Conv2d defaults: kaiming_uniform(a = sqrt 5) weights and bias, both U(+-1/sqrt(fan_in));
        // drawn in torch's order, stored (O, kH, kW, I)
        const auto& wshape = params[p.kind == Kind::conv_weight ? i : i - 1].shape;
        const int o = wshape[0], ci = wshape[1], k = wshape[2];
        const double bound = 1.0 / std::sqrt(double(ci) * k * k);
        if (p.kind == Kind::conv_bias) {
          for (int j = 0; j < o; ++j) dst[j] = float(r.uniform(-bound, bound));
          break;
        }
        for (int oo = 0; oo < o; ++oo)
          for (int c = 0; c < ci; ++c)
            for (int y = 0; y < k; ++y)
              for (int x = 0; x < k; ++x) dst[ohwi(oo, c, y, x, ci, k)] = float(r.uniform(-bound, bound));
        break;
      }
      case Kind::bn_scale: std::fill(dst, dst + p.size(), 1.0f); break;
      case Kind::bn_shift:
      case Kind::linear_bias: std::fill(dst, dst + p.size(), 0.0f); break;
      case Kind::linear_weight: orthogonal(r, p.shape[0], p.shape[1], dst); break;
    }
  }
  // running mean 0, running var 1
  std::size_t off = 0;
  for (int l = 0; l < 3; ++l) {
    std::fill(running.begin() + off, running.begin() + off + kConvOut[l], 0.0f);
    std::fill(running.begin() + off + kConvOut[l], running.begin() + off + 2 * kConvOut[l], 1.0f);
    off += 2 * kConvOut[l];
  }
}

std::vector<float> Weights::canonical() const {
  std::vector<float> out;
  out.reserve(parameter_count() + running.size());
  for (std::size_t i = 0; i < params.size(); ++i) {
    const auto& p = params[i];
    const float* src = at(i);
    if (p.kind != Kind::conv_weight) {
      out.insert(out.end(), src, src + p.size());
      continue;
    }
    const int o = p.shape[0], ci = p.shape[1], k = p.shape[2];
    for (int oo = 0; oo < o; ++oo)
      for (int c = 0; c < ci; ++c)
        for (int y = 0; y < k; ++y)
          for (int x = 0; x < k; ++x) out.push_back(src[ohwi(oo, c, y, x, ci, k)]);
  }
  out.insert(out.end(), running.begin(), running.end());
  return out;
}

void Weights::set_canonical(const std::vector<float>& values) {
  PLGA_CHECK(values.size() == parameter_count() + running.size(), "canonical weights of the wrong size");
  std::size_t pos = 0;
  for (std::size_t i = 0; i < params.size(); ++i) {
    const auto& p = params[i];
    float* dst = at(i);
    if (p.kind != Kind::conv_weight) {
      std::copy_n(values.begin() + long(pos), p.size(), dst);
      pos += p.size();
      continue;
    }
    const int o = p.shape[0], ci = p.shape[1], k = p.shape[2];
    for (int oo = 0; oo < o; ++oo)
      for (int c = 0; c < ci; ++c)
        for (int y = 0; y < k; ++y)
          for (int x = 0; x < k; ++x) dst[ohwi(oo, c, y, x, ci, k)] = values[pos++];
  }
  std::copy(values.begin() + long(pos), values.end(), running.begin());
}

std::vector<std::pair<std::string, std::vector<int>>> Weights::canonical_layout() const {
  std::vector<std::pair<std::string, std::vector<int>>> out;
  for (const auto& p : params) out.emplace_back(p.name, p.shape);
  const char* bn_names[3] = {"conv.2", "conv.5", "conv.8"};
  for (int l = 0; l < 3; ++l) {
    out.emplace_back(std::string(bn_names[l]) + ".running_mean", std::vector<int>{kConvOut[l]});
    out.emplace_back(std::string(bn_names[l]) + ".running_var", std::vector<int>{kConvOut[l]});
  }
  return out;
}

Normaliser Normaliser::fit(const Dataset& data) {
  const std::size_t n = data.size();
  const int a = data.action_dim;
  Normaliser z;
  z.mean.resize(a);
  z.std.resize(a);
  for (int j = 0; j < a; ++j) {
    double sum = 0, sq = 0;
    for (std::size_t i = 0; i < n; ++i) sum += data.actions[i * a + j];
    const double mean = sum / double(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double d = data.actions[i * a + j] - mean;
      sq += d * d;
    }
    z.mean[j] = float(mean);
    z.std[j] = std::max(float(std::sqrt(sq / double(n))), std_floor);
  }
  return z;
}

}  // namespace plga::policy::internal
