#pragma once
// The VIMA-Bench top-down camera: orthographic, straight down over the workspace, one draw producing an RGB
// image and an exact object-id segmentation image. Image row 0 is the far edge (x = x_max), column 0 the
// left edge (y = y_max), so the robot stands below the image looking up.
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "config/catalog.hpp"
#include "config/settings.hpp"
#include "core/types.hpp"

namespace plga::render {

/// One rendered view.
struct Frame {
  cv::Mat rgb;           ///< CV_8UC3, channel order R, G, B
  cv::Mat segmentation;  ///< CV_8UC1, object id per pixel, 0 = table
};

/// Pixel (column, row) of a world point on the table, and back. Continuous: pixel centres at +0.5.
struct Camera {
  Workspace workspace;
  int width = 256, height = 128;
  Eigen::Vector2d pixel_of(double x, double y) const;
  Eigen::Vector2d world_of(double column, double row) const;
  double metres_per_pixel() const { return (workspace.x_max - workspace.x_min) / height; }
};

class Renderer {
 public:
  Renderer(const Catalog& catalog, const RenderSettings& settings, const Workspace& workspace);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Render the objects of `scene` at their poses; object ids become segmentation values.
  Frame render(const Scene& scene);

  const Camera& camera() const { return camera_; }
  /// The GL renderer and version string, recorded with every output.
  std::string gl_description() const;

 private:
  struct Gl;
  const Catalog& catalog_;
  RenderSettings settings_;
  Camera camera_;
  std::unique_ptr<Gl> gl_;
};

}  // namespace plga::render
