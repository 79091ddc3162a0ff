#include "render/gl_context.hpp"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <cstdlib>
#include <vector>

#include "core/error.hpp"

namespace plga::render {

struct GlContext::Handle {
  OSMesaContext context = nullptr;
  std::vector<unsigned char> buffer;  // the default framebuffer; drawing goes to an FBO
  int width = 0, height = 0;
  ~Handle() {
    if (!context) return;
    // unbind first: Mesa frees the framebuffer only when no context holds it
    if (OSMesaGetCurrentContext() == context) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(context);
  }
};

GlContext::GlContext(int width, int height) : handle_(std::make_unique<Handle>()) {
  setenv("LP_NUM_THREADS", "0", 0);  // 0: keep a value the user chose
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  handle_->context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!handle_->context)
    throw UserError("OSMesa could not create an OpenGL 3.3 core context (install libosmesa6, or run scripts/setup.sh)");
  handle_->width = width;
  handle_->height = height;
  handle_->buffer.resize(static_cast<std::size_t>(width) * height * 4);
  make_current();
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  description_ = std::string(renderer ? renderer : "?") + "; " + (version ? version : "?");
}

GlContext::~GlContext() = default;

void GlContext::make_current() {
  if (OSMesaGetCurrentContext() == handle_->context) return;
  if (!OSMesaMakeCurrent(handle_->context, handle_->buffer.data(), GL_UNSIGNED_BYTE, handle_->width, handle_->height))
    throw std::runtime_error("OSMesaMakeCurrent failed");
}

}  // namespace plga::render
