#include "policy/network.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "policy/policy.hpp"

namespace plga::policy::internal {
namespace {

constexpr float kBnEps = 1e-5f;
constexpr float kBnMomentum = 0.1f;
constexpr float kLeakySlope = 0.01f;

// the hot loops are compiled for AVX-512, AVX2 and baseline x86-64 and picked at load time; without FMA
// contraction (ISO C++ mode) every variant computes the same values
#if defined(__clang__)  // clang 14 drops the symbol of a cloned member function: one variant there
#define PLGA_VECTOR_CLONES
#else
#define PLGA_VECTOR_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#endif

// --- small dense kernels; loops are written so that -O3 vectorises them without reassociating sums,
// so results do not depend on the vector width the compiler picked

// y[i] = sum over k < n, in k order, of a[k * a_stride] * x[k * x_stride + i] for i < len: a linear
// combination of n rows, 64 columns at a time so that the sums stay in registers
[[gnu::always_inline]] inline void combine(const float* a, std::size_t a_stride, const float* x, std::size_t x_stride,
                                           int n, float* y, int len) {
  constexpr int kBlock = 64;
  int i0 = 0;
  for (; i0 + kBlock <= len; i0 += kBlock) {
    float acc[kBlock] = {};
    for (int k = 0; k < n; ++k) {
      const float c = a[k * a_stride];
      const float* xr = x + k * x_stride + i0;
      for (int j = 0; j < kBlock; ++j) acc[j] += c * xr[j];
    }
    std::copy_n(acc, kBlock, y + i0);
  }
  if (i0 == len) return;
  const int rest = len - i0;
  float acc[kBlock] = {};
  for (int k = 0; k < n; ++k) {
    const float c = a[k * a_stride];
    const float* xr = x + k * x_stride + i0;
    for (int j = 0; j < rest; ++j) acc[j] += c * xr[j];
  }
  std::copy_n(acc, rest, y + i0);
}

// sixteen independent partial sums, added in a fixed order: vectorisable and still deterministic
inline float dot(const float* a, const float* b, int n) {
  float acc[16] = {};
  int i = 0;
  for (; i + 16 <= n; i += 16)
    for (int k = 0; k < 16; ++k) acc[k] += a[i + k] * b[i + k];
  float s = 0;
  for (int k = 0; k < 16; ++k) s += acc[k];
  for (; i < n; ++i) s += a[i] * b[i];
  return s;
}

// y (B, out) = x (B, in) W^T + bias, W (out, in); rows of x are `ldx` apart
PLGA_VECTOR_CLONES void linear_forward(const float* x, int ldx, int batch, int in, const float* w, const float* bias,
                                       int out, float* y) {
  for (int b = 0; b < batch; ++b)
    for (int o = 0; o < out; ++o) y[b * out + o] = bias[o] + dot(w + std::size_t(o) * in, x + std::size_t(b) * ldx, in);
}

// gW = g^T x, gb = sum_b g, and gx (B, gx_cols) = g W[:, :gx_cols] when gx is not null
PLGA_VECTOR_CLONES void linear_backward(const float* x, int ldx, int batch, int in, const float* w, int out,
                                        const float* g, float* gw, float* gb, float* gx, int gx_cols) {
  for (int o = 0; o < out; ++o) {
    combine(g + o, std::size_t(out), x, std::size_t(ldx), batch, gw + std::size_t(o) * in, in);
    float s = 0;
    for (int b = 0; b < batch; ++b) s += g[b * out + o];
    gb[o] = s;
  }
  if (!gx) return;
  for (int b = 0; b < batch; ++b)
    combine(g + std::size_t(b) * out, 1, w, std::size_t(in), out, gx + std::size_t(b) * gx_cols, gx_cols);
}

// a = act(z): ReLU, or LeakyReLU (slope 0.01) for the third convolution
PLGA_VECTOR_CLONES void activate(const float* __restrict z, std::size_t n, bool leaky, float* __restrict a) {
  if (leaky)
    for (std::size_t i = 0; i < n; ++i) a[i] = z[i] * (z[i] > 0 ? 1.0f : kLeakySlope);
  else
    for (std::size_t i = 0; i < n; ++i) a[i] = std::max(z[i], 0.0f);
}

// per-channel sums of rows x channels values (channels-last) of f(value, channel): float partial sums over
// blocks of rows, added up in double, so the loops vectorise along the channels and stay accurate
template <class F>
void channel_sums(std::size_t rows, int channels, double* __restrict out, float* __restrict partial, F f) {
  constexpr std::size_t kBlock = 64;
  std::fill(out, out + channels, 0.0);
  for (std::size_t r0 = 0; r0 < rows; r0 += kBlock) {
    std::fill(partial, partial + channels, 0.0f);
    for (std::size_t r = r0; r < std::min(rows, r0 + kBlock); ++r)
      for (int c = 0; c < channels; ++c) partial[c] += f(r * std::size_t(channels) + c, c);
    for (int c = 0; c < channels; ++c) out[c] += partial[c];
  }
}

// a = act(z), y = BN(a) over rows of `channels` values. Training (`update` = the running statistics, mean
// then var) uses the batch statistics, saves them and updates the running ones (torch's momentum 0.1,
// unbiased running variance); inference (`update` null) normalises with `running`.
PLGA_VECTOR_CLONES void bn_forward(const float* __restrict z, std::size_t rows, int channels, bool leaky,
                                   const float* gamma, const float* beta, const float* running, float* update,
                                   float* __restrict a, float* __restrict y, float* save_mean, float* save_invstd,
                                   float* scratch) {
  activate(z, rows * channels, leaky, a);
  float* scale = scratch;
  float* shift = scratch + channels;
  float* mean_f = scratch + 2 * channels;
  float* partial = scratch + 3 * channels;
  if (update) {
    std::vector<double> sum(channels), sq(channels);
    channel_sums(rows, channels, sum.data(), partial, [&](std::size_t i, int) { return a[i]; });
    for (int c = 0; c < channels; ++c) mean_f[c] = float(sum[c] / double(rows));
    channel_sums(rows, channels, sq.data(), partial, [&](std::size_t i, int c) {
      const float d = a[i] - mean_f[c];
      return d * d;
    });
    for (int c = 0; c < channels; ++c) {
      const double var = sq[c] / double(rows);
      const double invstd = 1.0 / std::sqrt(var + kBnEps);
      save_mean[c] = mean_f[c];
      save_invstd[c] = float(invstd);
      scale[c] = float(invstd * gamma[c]);
      shift[c] = float(beta[c] - mean_f[c] * invstd * gamma[c]);
      const double unbiased = rows > 1 ? var * double(rows) / double(rows - 1) : var;
      update[c] = float((1 - kBnMomentum) * update[c] + kBnMomentum * mean_f[c]);
      update[channels + c] = float((1 - kBnMomentum) * update[channels + c] + kBnMomentum * unbiased);
    }
  } else {
    for (int c = 0; c < channels; ++c) {
      const double invstd = 1.0 / std::sqrt(double(running[channels + c]) + kBnEps);
      scale[c] = float(invstd * gamma[c]);
      shift[c] = float(beta[c] - running[c] * invstd * gamma[c]);
    }
  }
  for (std::size_t r = 0; r < rows; ++r) {
    const float* ar = a + r * channels;
    float* yr = y + r * channels;
    for (int c = 0; c < channels; ++c) yr[c] = ar[c] * scale[c] + shift[c];
  }
}

// d loss / d z of y = BN(act(z)) in training mode from a = act(z) (a > 0 exactly where z > 0); also
// d gamma and d beta
PLGA_VECTOR_CLONES void bn_backward(const float* __restrict a, std::size_t rows, int channels, bool leaky,
                                    const float* gamma, const float* mean, const float* invstd,
                                    const float* __restrict dy, float* __restrict dz, float* dgamma, float* dbeta,
                                    float* scratch) {
  std::vector<double> sum_dy(channels), sum_dy_centred(channels);
  float* partial = scratch;
  channel_sums(rows, channels, sum_dy.data(), partial, [&](std::size_t i, int) { return dy[i]; });
  channel_sums(rows, channels, sum_dy_centred.data(), partial,
               [&](std::size_t i, int c) { return dy[i] * (a[i] - mean[c]); });
  float* k = scratch;
  float* mean_dy = scratch + channels;
  float* xhat_k = scratch + 2 * channels;  // invstd * mean(dy * xhat)
  for (int c = 0; c < channels; ++c) {
    const double sum_dy_xhat = sum_dy_centred[c] * invstd[c];
    dbeta[c] = float(sum_dy[c]);
    dgamma[c] = float(sum_dy_xhat);
    k[c] = gamma[c] * invstd[c];
    mean_dy[c] = float(sum_dy[c] / double(rows));
    xhat_k[c] = float(sum_dy_xhat / double(rows) * invstd[c]);
  }
  const float slope = leaky ? kLeakySlope : 0.0f;
  for (std::size_t r = 0; r < rows; ++r) {
    const float* ar = a + r * channels;
    const float* dyr = dy + r * channels;
    float* dzr = dz + r * channels;
    for (int c = 0; c < channels; ++c) {
      const float g = k[c] * (dyr[c] - mean_dy[c] - (ar[c] - mean[c]) * xhat_k[c]);
      dzr[c] = g * (ar[c] > 0 ? 1.0f : slope);
    }
  }
}

}  // namespace

struct Workspace {
  Architecture arch;
  int batch = 0;
  ConvGeometry geom[3];
  const float* input = nullptr;  // the images of the last forward pass
  std::vector<float> a[3];       // activations (ReLU or LeakyReLU of the convolution), kept for backward
  std::vector<float> y[3];       // batch-norm outputs
  std::vector<float> scratch;    // per-channel temporaries of batch norm
  std::vector<float> mean[3], invstd[3];
  std::vector<float> feat;                 // (B, F) in torch's flatten order (C, H, W)
  std::vector<float> proj, cat, hid, act;  // GCBC: image projection, [proj, text], MLP pre- and post-ReLU
  // backward
  std::vector<float> grads;  // non-convolution parameter gradients, at the store's offsets
  std::vector<float> g_feat, g_cat, g_act, g_y3, g_z[3];
  ConvGrads conv_grads[3];
};

std::unique_ptr<Workspace, void (*)(Workspace*)> make_workspace(const Architecture& a, int batch, bool training) {
  std::unique_ptr<Workspace, void (*)(Workspace*)> ws(new Workspace, [](Workspace* p) { delete p; });
  ws->arch = a;
  ws->batch = batch;
  for (int l = 0; l < 3; ++l) {
    ws->geom[l] = a.conv(l, batch);
    const auto& g = ws->geom[l];
    const std::size_t n = std::size_t(batch) * g.out_height() * g.out_width() * g.out_channels;
    ws->a[l].assign(n, 0.0f);
    ws->y[l].assign(n, 0.0f);
    if (training) ws->g_z[l].assign(n, 0.0f);
    ws->mean[l].assign(g.out_channels, 0.0f);
    ws->invstd[l].assign(g.out_channels, 0.0f);
  }
  const int f = a.features(), h = Architecture::hidden;
  ws->scratch.assign(4 * 64, 0.0f);
  ws->feat.assign(std::size_t(batch) * f, 0.0f);
  if (a.gcbc()) {
    ws->proj.assign(std::size_t(batch) * h, 0.0f);
    ws->cat.assign(std::size_t(batch) * (h + a.text_dim), 0.0f);
    ws->hid.assign(std::size_t(batch) * h, 0.0f);
    ws->act.assign(std::size_t(batch) * h, 0.0f);
  }
  if (!training) return ws;
  ws->g_feat.assign(std::size_t(batch) * f, 0.0f);
  ws->g_y3.assign(std::size_t(batch) * f, 0.0f);
  if (a.gcbc()) {
    ws->g_cat.assign(std::size_t(batch) * h, 0.0f);
    ws->g_act.assign(std::size_t(batch) * h, 0.0f);
  }
  return ws;
}

namespace {

// `update` is w's running statistics in training, null in inference
void forward_impl(const Weights& w, float* update, Workspace& ws, const float* images, const float* text, float* out) {
  const auto& a = w.arch;
  const int batch = ws.batch;
  ws.input = images;
  const float* in = images;
  std::size_t running_off = 0;
  for (int l = 0; l < 3; ++l) {
    const auto& g = ws.geom[l];
    const std::size_t p = std::size_t(4 * l);  // conv weight, conv bias, bn scale, bn shift
    const Buffer z = conv_forward(g, in, w.at(p), w.at(p + 1));
    const std::size_t rows = std::size_t(batch) * g.out_height() * g.out_width();
    bn_forward(z.data, rows, g.out_channels, l == 2, w.at(p + 2), w.at(p + 3), w.running.data() + running_off,
               update ? update + running_off : nullptr, ws.a[l].data(), ws.y[l].data(), ws.mean[l].data(),
               ws.invstd[l].data(), ws.scratch.data());
    running_off += 2 * std::size_t(g.out_channels);
    in = ws.y[l].data();
  }
  // flatten in torch's (C, H, W) order
  const auto& g3 = ws.geom[2];
  const int spatial = g3.out_height() * g3.out_width(), c3 = g3.out_channels, f = a.features();
  for (int b = 0; b < batch; ++b)
    for (int s = 0; s < spatial; ++s)
      for (int c = 0; c < c3; ++c)
        ws.feat[std::size_t(b) * f + c * spatial + s] = ws.y[2][(std::size_t(b) * spatial + s) * c3 + c];
  if (!a.gcbc()) {
    linear_forward(ws.feat.data(), f, batch, f, w.at(12), w.at(13), a.action_dim, out);
    return;
  }
  const int h = Architecture::hidden, t = a.text_dim, wide = h + t;
  linear_forward(ws.feat.data(), f, batch, f, w.at(12), w.at(13), h, ws.proj.data());
  for (int b = 0; b < batch; ++b) {
    std::copy_n(ws.proj.data() + std::size_t(b) * h, h, ws.cat.data() + std::size_t(b) * wide);
    std::copy_n(text + std::size_t(b) * t, t, ws.cat.data() + std::size_t(b) * wide + h);
  }
  linear_forward(ws.cat.data(), wide, batch, wide, w.at(14), w.at(15), h, ws.hid.data());
  for (std::size_t i = 0; i < ws.hid.size(); ++i) ws.act[i] = std::max(ws.hid[i], 0.0f);
  linear_forward(ws.act.data(), h, batch, h, w.at(16), w.at(17), a.action_dim, out);
}

}  // namespace

void forward(Weights& w, Workspace& ws, const float* images_nhwc, const float* text, float* out, bool training) {
  forward_impl(w, training ? w.running.data() : nullptr, ws, images_nhwc, text, out);
}

void forward_eval(const Weights& w, Workspace& ws, const float* images_nhwc, const float* text, float* out) {
  forward_impl(w, nullptr, ws, images_nhwc, text, out);
}

double loss_and_gradient(const float* out, const float* target, int batch, int action_dim, float* grad_out) {
  double loss = 0;
  for (int b = 0; b < batch; ++b) {
    const float* o = out + std::size_t(b) * action_dim;
    const float* t = target + std::size_t(b) * action_dim;
    float* g = grad_out + std::size_t(b) * action_dim;
    double sq = 0;
    for (int j = 0; j < action_dim; ++j) sq += double(o[j] - t[j]) * double(o[j] - t[j]);
    const double norm = std::sqrt(sq);
    loss += norm;
    // d |d| / d d = d / |d|, zero at zero as torch's norm backward
    const float k = norm > 0 ? float(1.0 / (norm * batch)) : 0.0f;
    for (int j = 0; j < action_dim; ++j) g[j] = (o[j] - t[j]) * k;
  }
  return loss / batch;
}

std::vector<const float*> backward(const Weights& w, Workspace& ws, const float* grad_out) {
  const auto& a = w.arch;
  const int batch = ws.batch, f = a.features();
  if (ws.grads.size() != w.store.size()) ws.grads.assign(w.store.size(), 0.0f);
  float* gs = ws.grads.data();
  auto grad = [&](std::size_t i) { return gs + w.params[i].offset; };
  if (!a.gcbc()) {
    linear_backward(ws.feat.data(), f, batch, f, w.at(12), a.action_dim, grad_out, grad(12), grad(13), ws.g_feat.data(),
                    f);
  } else {
    const int h = Architecture::hidden, wide = h + a.text_dim;
    linear_backward(ws.act.data(), h, batch, h, w.at(16), a.action_dim, grad_out, grad(16), grad(17), ws.g_act.data(),
                    h);
    for (std::size_t i = 0; i < ws.g_act.size(); ++i) ws.g_act[i] = ws.hid[i] > 0 ? ws.g_act[i] : 0.0f;
    // the text needs no gradient: only the projection's columns of the concatenation
    linear_backward(ws.cat.data(), wide, batch, wide, w.at(14), h, ws.g_act.data(), grad(14), grad(15), ws.g_cat.data(),
                    h);
    linear_backward(ws.feat.data(), f, batch, f, w.at(12), h, ws.g_cat.data(), grad(12), grad(13), ws.g_feat.data(), f);
  }
  // un-flatten to channels-last
  const auto& g3 = ws.geom[2];
  const int spatial = g3.out_height() * g3.out_width(), c3 = g3.out_channels;
  for (int b = 0; b < batch; ++b)
    for (int s = 0; s < spatial; ++s)
      for (int c = 0; c < c3; ++c)
        ws.g_y3[(std::size_t(b) * spatial + s) * c3 + c] = ws.g_feat[std::size_t(b) * f + c * spatial + s];
  const float* dy = ws.g_y3.data();
  for (int l = 2; l >= 0; --l) {
    const auto& g = ws.geom[l];
    const std::size_t p = std::size_t(4 * l);
    const std::size_t rows = std::size_t(batch) * g.out_height() * g.out_width();
    bn_backward(ws.a[l].data(), rows, g.out_channels, l == 2, w.at(p + 2), ws.mean[l].data(), ws.invstd[l].data(), dy,
                ws.g_z[l].data(), grad(p + 2), grad(p + 3), ws.scratch.data());
    const float* x = l == 0 ? ws.input : ws.y[l - 1].data();
    ws.conv_grads[l] = conv_backward(g, ws.g_z[l].data(), x, w.at(p), l > 0);
    if (l > 0) dy = ws.conv_grads[l].input.data;
  }
  std::vector<const float*> out(w.params.size());
  for (std::size_t i = 0; i < w.params.size(); ++i) out[i] = grad(i);
  for (int l = 0; l < 3; ++l) {
    out[4 * l] = ws.conv_grads[l].weight.data;
    out[4 * l + 1] = ws.conv_grads[l].bias.data;
  }
  return out;
}

Adam::Adam(const Weights& w, double lr, double beta1, double beta2, double eps)
    : m_(w.store.size(), 0.0f), v_(w.store.size(), 0.0f), lr_(lr), beta1_(beta1), beta2_(beta2), eps_(eps) {}

PLGA_VECTOR_CLONES void Adam::step(Weights& w, const std::vector<const float*>& grads) {
  ++t_;
  const double bc1 = 1 - std::pow(beta1_, t_), bc2 = 1 - std::pow(beta2_, t_);
  const float b1 = float(beta1_), nb1 = float(1 - beta1_), b2 = float(beta2_), nb2 = float(1 - beta2_);
  const float step = float(lr_ / bc1), inv_sqrt_bc2 = float(1 / std::sqrt(bc2)), eps = float(eps_);
  for (std::size_t i = 0; i < w.params.size(); ++i) {
    const std::size_t off = w.params[i].offset, n = w.params[i].size();
    float* p = w.store.data() + off;
    float* m = m_.data() + off;
    float* v = v_.data() + off;
    const float* g = grads[i];
    for (std::size_t j = 0; j < n; ++j) {
      m[j] = b1 * m[j] + nb1 * g[j];
      v[j] = b2 * v[j] + nb2 * g[j] * g[j];
      p[j] -= step * (m[j] / (std::sqrt(v[j]) * inv_sqrt_bc2 + eps));
    }
  }
}

std::vector<float> to_channels_last(const float* nchw, int n, int c, int h, int w) {
  std::vector<float> out(std::size_t(n) * c * h * w);
  const std::size_t plane = std::size_t(h) * w;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < c; ++k)
      for (std::size_t s = 0; s < plane; ++s)
        out[(std::size_t(i) * plane + s) * c + k] = nchw[(std::size_t(i) * c + k) * plane + s];
  return out;
}

}  // namespace plga::policy::internal
