#pragma once
// What a method sees of a scene: the top-down RGB, the segmentation, and the captioner's reading of it
// (features and phrases). Roles and the hidden preference are not in it.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "perception/captioner.hpp"
#include "render/renderer.hpp"

namespace plga::perception {

struct Observation {
  cv::Mat rgb;           ///< CV_8UC3, camera size
  cv::Mat segmentation;  ///< object ids
  SceneCaption caption;
  std::vector<std::string> phrases;
};

Observation observe(render::Renderer& renderer, const Scene& scene, const Workspace& workspace);

/// Where each thing of a scene lies, by its feature: what the caption's centroids say, in table metres.
std::vector<std::pair<Feature, PlanarPose>> things_of(const Scene& scene);

}  // namespace plga::perception
