#pragma once
// Pictures for people: actions drawn on observations, and contact sheets of many scenes.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/types.hpp"
#include "render/renderer.hpp"

namespace plga::render {

/// `rgb` scaled up by `scale`, with the executed tip path (thin line), the pick (circle) and the place
/// (cross) of `action` drawn on it.
cv::Mat draw_action(const cv::Mat& rgb, const Camera& camera, const Action& action, const Trajectory* executed,
                    int scale);

/// Tiles in a grid of `columns`, each with a caption strip above it. All tiles must share one size.
cv::Mat contact_sheet(const std::vector<cv::Mat>& tiles, const std::vector<std::string>& captions, int columns);

}  // namespace plga::render
