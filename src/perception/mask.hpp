#pragma once
#include <opencv2/core.hpp>

#include "core/types.hpp"

namespace plga::perception {

/// The policy input size of the authors' CNN (rows, columns).
inline constexpr int kMaskRows = 36;
inline constexpr int kMaskCols = 72;

struct Mask {
  cv::Mat full;   ///< CV_8UC1 at the camera size, 255 where a relevant object is seen, else 0
  cv::Mat small;  ///< CV_8UC1 36 x 72, 255 where any of the covered area is relevant
};

/// Instantiate a feature set: the pixels of every object of `scene` whose (type, texture) is in `relevant`.
Mask instantiate(const cv::Mat& segmentation, const Scene& scene, const FeatureSet& relevant);
/// The same for a set of object ids (1..255; others are ignored): what instantiate does once it knows them.
Mask instantiate_ids(const cv::Mat& segmentation, const std::vector<int>& ids);

}  // namespace plga::perception
