#pragma once
// Textualisation and instantiation (LGA's C and C^-1): a segmentation image plus the scene becomes a
// feature set, and a set of relevant features becomes a binary mask over the observation.
#include <nlohmann/json.hpp>
#include <vector>

#include <opencv2/core.hpp>

#include "config/settings.hpp"
#include "core/types.hpp"
#include "render/renderer.hpp"

namespace plga::perception {

/// What the captioner sees of one object.
struct Caption {
  int id = 0;
  std::string type;
  std::string texture;
  int pixels = 0;                  ///< visible pixels in the segmentation image
  Eigen::Vector2d centroid_px;     ///< (column, row) mean of the visible pixels
  Eigen::Vector2d centroid_world;  ///< (x, y) on the table, m
};

struct SceneCaption {
  std::vector<Caption> objects;  ///< visible objects, in id order
  FeatureSet features() const;   ///< the (type, texture) pairs, sorted, unique
};

/// Caption the visible objects of `scene` from its segmentation image.
SceneCaption caption(const cv::Mat& segmentation, const Scene& scene, const render::Camera& camera);

nlohmann::json to_json(const SceneCaption& caption);

/// One phrase per visible object for a language model: "red tomato (near left)". The place is a third of
/// the workspace each way (near/middle/far from the robot, left/centre/right), so scenes whose objects only
/// moved still differ in words.
std::vector<std::string> phrases(const SceneCaption& caption, const Workspace& workspace);

}  // namespace plga::perception
