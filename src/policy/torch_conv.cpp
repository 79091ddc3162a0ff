// The policy module's only libtorch translation unit (each one costs about 30 s and 1 GB to compile), built
// as libplga_torch.so: convolutions through oneDNN, thread pinning, and an autograd reference of the whole
// network for tests. It exports one symbol, plga_torch_ops_v1, and needs no other code of plga-bench.
#include <ATen/ATen.h>
#include <ATen/Parallel.h>
#include <c10/core/InferenceMode.h>

#include "policy/network.hpp"

namespace plga::policy::internal {
namespace {

constexpr auto kChannelsLast = at::MemoryFormat::ChannelsLast;

// a (N, C, H, W) view with channels-last strides over memory we own; torch never writes to it
at::Tensor view_nhwc(const float* data, std::int64_t n, std::int64_t c, std::int64_t h, std::int64_t w) {
  return at::from_blob(const_cast<float*>(data), {n, c, h, w}, {h * w * c, 1, w * c, c}, at::kFloat);
}

// results come back channels-last (biases contiguous); a copy only if torch ever decides otherwise
Buffer hold(at::Tensor t, at::MemoryFormat format) {
  if (!t.is_contiguous(format)) t = t.contiguous(format);
  auto owner = std::make_shared<at::Tensor>(std::move(t));
  return {owner, owner->data_ptr<float>()};
}

void pin_threads(int threads) {
  if (at::get_num_threads() != threads) at::set_num_threads(threads);
}

Buffer torch_forward(const ConvGeometry& g, const float* x, const float* w, const float* b) {
  c10::InferenceMode guard;
  const auto xt = view_nhwc(x, g.batch, g.in_channels, g.height, g.width);
  const auto wt = view_nhwc(w, g.out_channels, g.in_channels, g.kernel, g.kernel);
  const auto bt = at::from_blob(const_cast<float*>(b), {g.out_channels}, at::kFloat);
  // straight to oneDNN: at::convolution would pick im2col and reference BLAS for batch 1 and small kernels
  return hold(at::mkldnn_convolution(xt, wt, bt, {0, 0}, {g.stride, g.stride}, {1, 1}, 1), kChannelsLast);
}

ConvGrads torch_backward(const ConvGeometry& g, const float* dy, const float* x, const float* w, bool need_input) {
  c10::InferenceMode guard;
  const auto dyt = view_nhwc(dy, g.batch, g.out_channels, g.out_height(), g.out_width());
  const auto xt = view_nhwc(x, g.batch, g.in_channels, g.height, g.width);
  const auto wt = view_nhwc(w, g.out_channels, g.in_channels, g.kernel, g.kernel);
  const std::int64_t bias_size = g.out_channels;
  auto [dx, dw, db] = at::convolution_backward(dyt, xt, wt, at::IntArrayRef(&bias_size, 1), {g.stride, g.stride},
                                               {0, 0}, {1, 1}, false, {0, 0}, 1, {need_input, true, true});
  ConvGrads out;
  if (need_input) out.input = hold(std::move(dx), kChannelsLast);
  out.weight = hold(std::move(dw), kChannelsLast);
  out.bias = hold(std::move(db), at::MemoryFormat::Contiguous);
  return out;
}

Reference reference(const Architecture& a, const std::vector<float>& values, const CanonicalLayout& layout,
                    const float* images_nchw, const float* text, const float* target, int batch) {
  // canonical values into tensors that autograd tracks, in torch's order and layouts
  std::vector<at::Tensor> params, running;
  std::size_t pos = 0;
  for (const auto& [name, shape] : layout) {
    std::vector<std::int64_t> sizes(shape.begin(), shape.end());
    std::int64_t n = 1;
    for (auto s : sizes) n *= s;
    auto t = at::from_blob(const_cast<float*>(values.data() + pos), sizes, at::kFloat).clone();
    pos += std::size_t(n);
    if (name.find("running") == std::string::npos) {
      t.requires_grad_(true);
      params.push_back(t);
    } else {
      running.push_back(t);
    }
  }
  const auto images =
      at::from_blob(const_cast<float*>(images_nchw), {batch, a.channels, a.height, a.width}, at::kFloat);
  const auto y = at::from_blob(const_cast<float*>(target), {batch, a.action_dim}, at::kFloat);
  const auto t = a.gcbc() ? at::from_blob(const_cast<float*>(text), {batch, a.text_dim}, at::kFloat) : at::Tensor();
  // the peer's modules written out: Conv-ReLU-BN twice, Conv-LeakyReLU-BN, flatten, the head
  auto net = [&](bool training) {
    auto x = images;
    const std::int64_t strides[3] = {4, 2, 1};
    for (int l = 0; l < 3; ++l) {
      x = at::conv2d(x, params[4 * l], params[4 * l + 1], {strides[l], strides[l]});
      x = l == 2 ? at::leaky_relu(x, 0.01) : at::relu(x);
      x = at::batch_norm(x, params[4 * l + 2], params[4 * l + 3], running[2 * l], running[2 * l + 1], training, 0.1,
                         1e-5, false);
    }
    x = x.flatten(1);
    if (!a.gcbc()) return at::linear(x, params[12], params[13]);
    auto h = at::cat({at::linear(x, params[12], params[13]), t}, 1);
    return at::linear(at::relu(at::linear(h, params[14], params[15])), params[16], params[17]);
  };
  auto loss = at::norm(net(true) - y, 2, {1}).mean();
  loss.backward();
  Reference r;
  r.loss = loss.item<double>();
  for (auto& p : params) {
    auto gr = p.grad().contiguous();
    r.gradients.insert(r.gradients.end(), gr.data_ptr<float>(), gr.data_ptr<float>() + gr.numel());
  }
  for (auto& rt : running) r.running.insert(r.running.end(), rt.data_ptr<float>(), rt.data_ptr<float>() + rt.numel());
  // inference with the updated running statistics
  c10::InferenceMode guard;
  const auto eval = net(false).contiguous();
  r.eval_output.assign(eval.data_ptr<float>(), eval.data_ptr<float>() + eval.numel());
  return r;
}

}  // namespace
}  // namespace plga::policy::internal

extern "C" __attribute__((visibility("default"))) const plga::policy::internal::TorchOps* plga_torch_ops_v1() {
  namespace p = plga::policy::internal;
  static const p::TorchOps ops{p::pin_threads, p::torch_forward, p::torch_backward, p::reference};
  return &ops;
}
