#pragma once
// Internals of the policy network, torch-free: the layer table, the parameters in one flat aligned store,
// and the hand-written parts of the forward and backward passes (batch norm, activations, linear layers,
// loss, Adam). Only the convolutions go through libtorch (oneDNN), in torch_conv.cpp, the module's one
// torch translation unit.
//
// Layouts: activations are channels-last (N, H, W, C), so that oneDNN needs no reorders between layers and
// batch norm runs along contiguous channels; convolution weights are stored (O, kH, kW, I), the layout
// libtorch returns their gradients in for channels-last activations. Linear weights are torch's (out, in).
// The canonical layout (hash, file) is torch's: conv weights (O, I, kH, kW).
// C++17 on purpose (no policy.hpp, no std::span): torch_conv.cpp includes it, and libtorch 1.13's headers
// compile as C++17 only with clang 14 (the sanitizer and fuzz build).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <string>
#include <utility>
#include <vector>

namespace plga {
class Rng;
}
namespace plga::policy {
struct Dataset;
}

namespace plga::policy::internal {

// index of conv weight element (o, c, y, x) stored (O, kH, kW, I)
inline std::size_t ohwi(int o, int c, int y, int x, int channels, int k) {
  return ((std::size_t(o) * k + y) * k + x) * channels + c;
}

/// std::allocator with 64-byte (cache line, AVX-512 register) alignment.
template <class T>
struct Aligned64 {
  using value_type = T;
  Aligned64() = default;
  template <class U>
  Aligned64(const Aligned64<U>&) {}
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t(64))); }
  void deallocate(T* p, std::size_t) { ::operator delete(p, std::align_val_t(64)); }
  template <class U>
  bool operator==(const Aligned64<U>&) const {
    return true;
  }
};

/// A float array owned by something else (a libtorch tensor), type-erased so no torch header is needed.
struct Buffer {
  std::shared_ptr<void> owner;
  float* data = nullptr;
};

/// One valid (unpadded) convolution.
struct ConvGeometry {
  int batch = 0, in_channels = 0, height = 0, width = 0, out_channels = 0, kernel = 0, stride = 1;
  int out_height() const { return (height - kernel) / stride + 1; }
  int out_width() const { return (width - kernel) / stride + 1; }
};

// --- libtorch: torch_conv.cpp, built as its own shared library (libplga_torch.so) and loaded by
// torch_library.cpp on the first call of one of these, so that only a process that trains or runs a network
// pays libtorch's static initialisation (about a second at every start of a program that links it) ---

/// Pin libtorch's and oneDNN's intra-op threads of the calling thread (no-op when already so).
void use_threads(int threads);
/// y = conv(x, w) + b; x (N, H, W, C), w (O, kH, kW, I), y (N, OH, OW, O).
Buffer conv_forward(const ConvGeometry& g, const float* x, const float* w, const float* b);
struct ConvGrads {
  Buffer input, weight, bias;  ///< input is empty unless asked for
};
/// Gradients of a convolution from dy (N, OH, OW, O), in the layouts of conv_forward.
ConvGrads conv_backward(const ConvGeometry& g, const float* dy, const float* x, const float* w, bool need_input);

// --- the network ---

enum class Kind { conv_weight, conv_bias, bn_scale, bn_shift, linear_weight, linear_bias };

/// One parameter tensor: canonical (torch) shape and where it lives in the flat store.
struct ParamSpec {
  std::string name;  ///< torch-style, e.g. "conv.0.weight", "fc.bias"
  Kind kind;
  std::vector<int> shape;  ///< canonical shape
  std::size_t offset = 0;  ///< into the flat store, 64-byte aligned
  std::size_t size() const;
};

/// Sizes of every layer, derived from the data's dimensions.
struct Architecture {
  int channels = 1, height = 36, width = 72, action_dim = 12, text_dim = 0;
  static constexpr int hidden = 100;  ///< GCBC's image projection and MLP width

  /// UserError when the image is too small for the three convolutions or a size is not positive.
  void validate() const;
  bool gcbc() const { return text_dim > 0; }
  ConvGeometry conv(int layer, int batch) const;  ///< layer 0, 1, 2
  int features() const;                           ///< flattened conv output (160 at 36 x 72)
};

/// Parameters (trainable) and batch-norm running statistics of one network.
struct Weights {
  Architecture arch;
  std::vector<ParamSpec> params;               ///< in torch's order
  std::vector<float, Aligned64<float>> store;  ///< all parameters, internal layouts, 64-byte aligned segments
  std::vector<float> running;                  ///< per BN layer: mean (C) then var (C); 3 layers

  explicit Weights(const Architecture& a);
  float* at(std::size_t i) { return store.data() + params[i].offset; }
  const float* at(std::size_t i) const { return store.data() + params[i].offset; }
  std::size_t parameter_count() const;

  /// Fill from `rng`: convolutions as torch's defaults (uniform +-1/sqrt(fan_in)), linear weights
  /// orthogonal, linear biases zero, batch norm scale 1, shift 0, running mean 0 and var 1.
  void initialise(const Rng& rng);

  /// Everything in canonical layout and torch's order, parameters then running mean and var per BN layer.
  std::vector<float> canonical() const;
  /// The inverse of canonical(); the size must match (checked by the caller).
  void set_canonical(const std::vector<float>& values);
  /// Names and canonical shapes in the order of canonical().
  std::vector<std::pair<std::string, std::vector<int>>> canonical_layout() const;
};

/// Per-dimension action standardisation: z = (a - mean) / std.
struct Normaliser {
  std::vector<float> mean, std;
  static constexpr float std_floor = 1e-3f;  ///< 1 mm or 1 mrad: below demonstration precision
  static Normaliser fit(const Dataset& data);
};

/// A training step's scratch memory and saved activations for one batch size.
struct Workspace;

/// The forward pass for `batch` observations (images (N, H, W, C), text (N, T)), writing standardised actions
/// to `out` (N, A). Training mode uses batch statistics and updates the running ones; the workspace keeps
/// what backward() needs.
void forward(Weights& w, Workspace& ws, const float* images_nhwc, const float* text, float* out, bool training);
/// Inference: running statistics, nothing updated.
void forward_eval(const Weights& w, Workspace& ws, const float* images_nhwc, const float* text, float* out);

/// Loss (batch mean of the L2 norms of out - target) and d loss / d out.
double loss_and_gradient(const float* out, const float* target, int batch, int action_dim, float* grad_out);

/// Gradients of every parameter after forward(training) given d loss / d out; one pointer per ParamSpec,
/// each valid until the next forward or backward on `ws`.
std::vector<const float*> backward(const Weights& w, Workspace& ws, const float* grad_out);

/// Adam (torch's formula, bias-corrected, no weight decay) over every parameter.
class Adam {
 public:
  Adam(const Weights& w, double lr, double beta1 = 0.9, double beta2 = 0.999, double eps = 1e-8);
  void step(Weights& w, const std::vector<const float*>& grads);

 private:
  std::vector<float> m_, v_;
  double lr_, beta1_, beta2_, eps_;
  int t_ = 0;
};

/// Scratch for `batch` observations; without `training` only what forward_eval() needs.
std::unique_ptr<Workspace, void (*)(Workspace*)> make_workspace(const Architecture& a, int batch, bool training = true);

/// Images (N, C, H, W) to channels-last (N, H, W, C).
std::vector<float> to_channels_last(const float* nchw, int n, int c, int h, int w);

/// Loss and canonical gradients of one batch computed by libtorch's autograd (ATen ops with torch's own
/// layers), for tests of the hand-written passes; also the BN running statistics after the step and the
/// inference outputs with them.
struct Reference {
  double loss = 0;
  std::vector<float> gradients;    ///< canonical order, parameters only
  std::vector<float> running;      ///< after the step, canonical order
  std::vector<float> eval_output;  ///< inference on the same batch with those running statistics (N, A)
};
Reference reference_step(const Weights& w, const float* images_nchw, const float* text, const float* target, int batch);

/// What libplga_torch.so exports through `plga_torch_ops_v1()`: the functions above, with the weights of
/// reference_step given as values (the library holds no code of this module but these functions).
using CanonicalLayout = std::vector<std::pair<std::string, std::vector<int>>>;
struct TorchOps {
  void (*use_threads)(int threads);
  Buffer (*conv_forward)(const ConvGeometry& g, const float* x, const float* w, const float* b);
  ConvGrads (*conv_backward)(const ConvGeometry& g, const float* dy, const float* x, const float* w, bool need_input);
  Reference (*reference_step)(const Architecture& a, const std::vector<float>& canonical, const CanonicalLayout& layout,
                              const float* images_nchw, const float* text, const float* target, int batch);
};

}  // namespace plga::policy::internal
