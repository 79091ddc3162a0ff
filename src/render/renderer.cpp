#include "render/renderer.hpp"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <cstddef>

#include <opencv2/imgproc.hpp>

#include "core/error.hpp"
#include "render/gl_context.hpp"
#include "render/mesh.hpp"
#include "render/textures.hpp"

namespace plga::render {

Eigen::Vector2d Camera::pixel_of(double x, double y) const {
  const auto& w = workspace;
  return {(w.y_max - y) / (w.y_max - w.y_min) * width, (w.x_max - x) / (w.x_max - w.x_min) * height};
}

Eigen::Vector2d Camera::world_of(double column, double row) const {
  const auto& w = workspace;
  return {w.x_max - row / height * (w.x_max - w.x_min), w.y_max - column / width * (w.y_max - w.y_min)};
}

namespace {

constexpr int kTextureSize = 64;

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 view_projection;
uniform mat4 model;
uniform float tile_size;
out vec3 world_normal;
out vec2 uv;
void main() {
  world_normal = mat3(model) * normal;
  uv = -position.yx / tile_size;  // fixed to the body, projected from above, upright in the image
  gl_Position = view_projection * model * vec4(position, 1.0);
}
)";

const char* kFragmentShader = R"(#version 330 core
in vec3 world_normal;
in vec2 uv;
uniform sampler2DArray textures;
uniform float layer;
uniform vec3 flat_color;
uniform bool textured;
uniform uint object_id;
uniform vec3 light;
uniform float ambient;
layout(location = 0) out vec4 color;
layout(location = 1) out uint segment;
void main() {
  vec3 albedo = textured ? texture(textures, vec3(uv, layer)).rgb : flat_color;
  float diffuse = max(dot(normalize(world_normal), light), 0.0);
  color = vec4(albedo * (ambient + (1.0 - ambient) * diffuse), 1.0);
  segment = object_id;
}
)";

GLuint compile(GLenum kind, const char* source) {
  const GLuint shader = glCreateShader(kind);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(shader, sizeof(log), nullptr, log);
    throw std::runtime_error(std::string("shader compilation failed: ") + log);
  }
  return shader;
}

// orthographic, looking down: +x up the image, +y to the left, higher z nearer
Eigen::Matrix4f view_projection(const Workspace& workspace) {
  const auto& w = workspace;
  const double z_near = -0.1, z_far = 0.6;
  Eigen::Matrix4f vp = Eigen::Matrix4f::Zero();
  vp(0, 1) = float(-2.0 / (w.y_max - w.y_min));
  vp(0, 3) = float((w.y_max + w.y_min) / (w.y_max - w.y_min));
  vp(1, 0) = float(2.0 / (w.x_max - w.x_min));
  vp(1, 3) = float(-(w.x_max + w.x_min) / (w.x_max - w.x_min));
  vp(2, 2) = float(-2.0 / (z_far - z_near));
  vp(2, 3) = float((z_far + z_near) / (z_far - z_near));
  vp(3, 3) = 1.0f;
  return vp;
}

}  // namespace

struct Renderer::Gl {
  GlContext context;
  GLuint program = 0, vao = 0, vbo = 0, textures = 0;
  GLuint fbo = 0, color_rb = 0, segment_rb = 0, depth_rb = 0;
  std::vector<std::pair<GLint, GLsizei>> ranges;  // first vertex and count, per catalog type
  GLint u_view_projection = -1, u_model = -1, u_layer = -1, u_flat = -1, u_textured = -1, u_id = -1;
  std::vector<unsigned char> rgba;

  Gl(int width, int height) : context(width, height) {}
  ~Gl() {
    context.make_current();
    glDeleteFramebuffers(1, &fbo);
    const GLuint rbs[] = {color_rb, segment_rb, depth_rb};
    glDeleteRenderbuffers(3, rbs);
    glDeleteTextures(1, &textures);
    glDeleteBuffers(1, &vbo);
    glDeleteVertexArrays(1, &vao);
    glDeleteProgram(program);
  }
  // the constructor's steps, in its order, each filling in the handles above
  void link_program(const RenderSettings& settings);
  void upload_meshes(const Catalog& catalog, const Workspace& workspace);
  void upload_textures(const Catalog& catalog);
  void make_framebuffer(int W, int H);
};

// the shaders, linked and in use, with the uniforms that do not change between frames
void Renderer::Gl::link_program(const RenderSettings& settings) {
  program = glCreateProgram();
  const GLuint vs = compile(GL_VERTEX_SHADER, kVertexShader), fs = compile(GL_FRAGMENT_SHADER, kFragmentShader);
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint linked = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &linked);
  PLGA_CHECK(linked, "shader program failed to link");
  glUseProgram(program);
  u_view_projection = glGetUniformLocation(program, "view_projection");
  u_model = glGetUniformLocation(program, "model");
  u_layer = glGetUniformLocation(program, "layer");
  u_flat = glGetUniformLocation(program, "flat_color");
  u_textured = glGetUniformLocation(program, "textured");
  u_id = glGetUniformLocation(program, "object_id");
  glUniform1f(glGetUniformLocation(program, "tile_size"), float(settings.tile_size));
  const Eigen::Vector3f light = settings.light_direction.normalized().cast<float>();
  glUniform3f(glGetUniformLocation(program, "light"), light.x(), light.y(), light.z());
  glUniform1f(glGetUniformLocation(program, "ambient"), float(settings.ambient));
  glUniform1i(glGetUniformLocation(program, "textures"), 0);
}

// one vertex buffer with every type's mesh, then a quad for the table
void Renderer::Gl::upload_meshes(const Catalog& catalog, const Workspace& workspace) {
  std::vector<Vertex> vertices;
  for (const auto& type : catalog.types()) {
    const auto mesh = mesh_of(type);
    ranges.emplace_back(static_cast<GLint>(vertices.size()), static_cast<GLsizei>(mesh.size()));
    vertices.insert(vertices.end(), mesh.begin(), mesh.end());
  }
  {
    const auto& w = workspace;
    const float x0 = float(w.x_min - 0.1), x1 = float(w.x_max + 0.1), y0 = float(w.y_min - 0.1),
                y1 = float(w.y_max + 0.1);
    ranges.emplace_back(static_cast<GLint>(vertices.size()), 6);
    for (auto [x, y] : {std::pair{x0, y0}, {x1, y0}, {x1, y1}, {x0, y0}, {x1, y1}, {x0, y1}})
      vertices.push_back({{x, y, 0.0f}, {0.0f, 0.0f, 1.0f}});
  }
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(1, &vbo);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(Vertex)), vertices.data(),
               GL_STATIC_DRAW);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, position)));
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, normal)));
  glEnableVertexAttribArray(0);
  glEnableVertexAttribArray(1);
}

// every texture is one layer of an array texture
void Renderer::Gl::upload_textures(const Catalog& catalog) {
  const auto& layers = catalog.textures();
  glGenTextures(1, &textures);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D_ARRAY, textures);
  glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_RGB8, kTextureSize, kTextureSize, static_cast<GLsizei>(layers.size()), 0,
               GL_RGB, GL_UNSIGNED_BYTE, nullptr);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const cv::Mat image = make_texture_image(layers[i], kTextureSize);
    PLGA_CHECK(image.isContinuous() && image.type() == CV_8UC3, "texture image must be continuous RGB");
    glTexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, 0, 0, static_cast<GLint>(i), kTextureSize, kTextureSize, 1, GL_RGB,
                    GL_UNSIGNED_BYTE, image.data);
  }
  glGenerateMipmap(GL_TEXTURE_2D_ARRAY);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_REPEAT);
}

// an offscreen framebuffer with a colour and an integer id attachment, written by the same draw
void Renderer::Gl::make_framebuffer(int W, int H) {
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  auto renderbuffer = [&](GLuint& rb, GLenum format, GLenum attachment) {
    glGenRenderbuffers(1, &rb);
    glBindRenderbuffer(GL_RENDERBUFFER, rb);
    glRenderbufferStorage(GL_RENDERBUFFER, format, W, H);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, attachment, GL_RENDERBUFFER, rb);
  };
  renderbuffer(color_rb, GL_RGBA8, GL_COLOR_ATTACHMENT0);
  renderbuffer(segment_rb, GL_R8UI, GL_COLOR_ATTACHMENT1);
  renderbuffer(depth_rb, GL_DEPTH_COMPONENT24, GL_DEPTH_ATTACHMENT);
  const GLenum buffers[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  glDrawBuffers(2, buffers);
  PLGA_CHECK(glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE, "offscreen framebuffer incomplete");
}

Renderer::Renderer(const Catalog& catalog, const RenderSettings& settings, const Workspace& workspace)
    : catalog_(catalog),
      settings_(settings),
      camera_{workspace, settings.width, settings.height},
      gl_(std::make_unique<Gl>(settings.width, settings.height)) {
  auto& g = *gl_;
  g.link_program(settings);
  g.upload_meshes(catalog, workspace);
  g.upload_textures(catalog);
  const int W = settings.width, H = settings.height;
  g.make_framebuffer(W, H);

  glViewport(0, 0, W, H);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_DITHER);
  glEnable(GL_CULL_FACE);
  glUniformMatrix4fv(g.u_view_projection, 1, GL_FALSE, view_projection(workspace).data());
  g.rgba.resize(static_cast<std::size_t>(W) * H * 4);
}

Renderer::~Renderer() = default;

std::string Renderer::gl_description() const { return gl_->context.description(); }

Frame Renderer::render(const Scene& scene) {
  auto& g = *gl_;
  g.context.make_current();
  glBindFramebuffer(GL_FRAMEBUFFER, g.fbo);
  glUseProgram(g.program);
  glBindVertexArray(g.vao);
  glBindTexture(GL_TEXTURE_2D_ARRAY, g.textures);

  const GLfloat black[] = {0, 0, 0, 1};
  const GLuint zero[] = {0, 0, 0, 0};
  const GLfloat far_depth = 1.0f;
  glClearBufferfv(GL_COLOR, 0, black);
  glClearBufferuiv(GL_COLOR, 1, zero);
  glClearBufferfv(GL_DEPTH, 0, &far_depth);

  // the table: id 0, flat colour
  const Eigen::Matrix4f identity = Eigen::Matrix4f::Identity();
  glUniformMatrix4fv(g.u_model, 1, GL_FALSE, identity.data());
  const Eigen::Vector3f table = settings_.table_color.cast<float>();
  glUniform3f(g.u_flat, table.x(), table.y(), table.z());
  glUniform1i(g.u_textured, 0);
  glUniform1ui(g.u_id, 0);
  glDrawArrays(GL_TRIANGLES, g.ranges.back().first, g.ranges.back().second);

  glUniform1i(g.u_textured, 1);
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const ObjectSpec& object = scene.objects[i];
    const Pose pose = resting_pose(catalog_, scene, i);
    PLGA_CHECK(object.id > 0 && object.id < 256, "object ids must be in 1..255 for the segmentation image");
    Eigen::Affine3f model = Eigen::Affine3f::Identity();
    model.translate(pose.position.cast<float>());
    model.rotate(pose.orientation.cast<float>());
    glUniformMatrix4fv(g.u_model, 1, GL_FALSE, model.matrix().data());
    glUniform1f(g.u_layer, float(catalog_.texture_index(object.texture)));
    glUniform1ui(g.u_id, static_cast<GLuint>(object.id));
    const auto [first, count] = g.ranges.at(static_cast<std::size_t>(catalog_.type_index(object.type)));
    glDrawArrays(GL_TRIANGLES, first, count);
  }

  // read back, flipping GL's bottom-up rows so that row 0 is the far edge
  const int W = settings_.width, H = settings_.height;
  Frame frame;
  cv::Mat rgba(H, W, CV_8UC4, g.rgba.data());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data);
  cv::Mat rgb;
  cv::cvtColor(rgba, rgb, cv::COLOR_RGBA2RGB);
  cv::flip(rgb, frame.rgb, 0);
  cv::Mat ids(H, W, CV_8UC1);
  glReadBuffer(GL_COLOR_ATTACHMENT1);
  glReadPixels(0, 0, W, H, GL_RED_INTEGER, GL_UNSIGNED_BYTE, ids.data);
  cv::flip(ids, frame.segmentation, 0);
  PLGA_CHECK(glGetError() == GL_NO_ERROR, "OpenGL reported an error while rendering");
  return frame;
}

}  // namespace plga::render
