// The libtorch functions of network.hpp, forwarded to libplga_torch.so, which is loaded on first use: a
// program that links libtorch pays about a second of its static initialisation at every start, and most
// runs of plga-bench (help, render, demos, checks, the loaders' tests) never touch a network.
#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/error.hpp"
#include "core/io.hpp"
#include "policy/network.hpp"

namespace plga::policy::internal {
namespace {

// PLGA_TORCH_LIBRARY, else where the install puts it beside the data: <prefix>/<libdir>/plga-bench, found
// from share/plga-bench as the data are (the build tree mirrors the install's layout)
std::filesystem::path library_path() {
  if (const char* file = std::getenv("PLGA_TORCH_LIBRARY"); file && *file) return file;
  return (share_dir() / PLGA_TORCH_FROM_SHARE).lexically_normal();
}

const TorchOps& ops() {
  // a failed load throws and is tried again on the next call; a loaded library is never closed
  static const TorchOps* const loaded = [] {
    const std::filesystem::path file = library_path();
    void* handle = ::dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* why = ::dlerror();
      throw UserError("plga-bench's libtorch part cannot be loaded from " + file.string() + ": " +
                      (why ? why : "unknown error") +
                      " (rebuild, reinstall, or set PLGA_TORCH_LIBRARY to libplga_torch.so)");
    }
    using Get = const TorchOps* (*)();
    const auto get = reinterpret_cast<Get>(::dlsym(handle, "plga_torch_ops_v1"));
    if (!get) throw UserError(file.string() + " is not plga-bench's libtorch part (no plga_torch_ops_v1)");
    return get();
  }();
  return *loaded;
}

}  // namespace

void use_threads(int threads) { ops().use_threads(threads); }

Buffer conv_forward(const ConvGeometry& g, const float* x, const float* w, const float* b) {
  return ops().conv_forward(g, x, w, b);
}

ConvGrads conv_backward(const ConvGeometry& g, const float* dy, const float* x, const float* w, bool need_input) {
  return ops().conv_backward(g, dy, x, w, need_input);
}

Reference reference_step(const Weights& w, const float* images_nchw, const float* text, const float* target,
                         int batch) {
  return ops().reference_step(w.arch, w.canonical(), w.canonical_layout(), images_nchw, text, target, batch);
}

}  // namespace plga::policy::internal
