#pragma once
// An offscreen OpenGL 3.3+ core context from OSMesa (llvmpipe), owned RAII.
#include <memory>
#include <string>

namespace plga::render {

class GlContext {
 public:
  /// Creates a core-profile context and makes it current. Sets LP_NUM_THREADS=0 first unless the
  /// environment already sets it (one rendering thread per context was measured fastest here).
  GlContext(int width, int height);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  /// Make this context current on the calling thread (cheap when it already is).
  void make_current();
  /// GL_RENDERER and GL_VERSION, e.g. "llvmpipe (LLVM 15.0.6, 256 bits); 4.5 (Core Profile) Mesa 22.3.6".
  const std::string& description() const { return description_; }

 private:
  struct Handle;
  std::unique_ptr<Handle> handle_;
  std::string description_;
};

}  // namespace plga::render
