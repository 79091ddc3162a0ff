#include "perception/mask.hpp"

#include <algorithm>
#include <array>

#include <opencv2/imgproc.hpp>

#include "core/error.hpp"

namespace plga::perception {

Mask instantiate(const cv::Mat& segmentation, const Scene& scene, const FeatureSet& relevant) {
  const FeatureSet wanted = normalized(relevant);
  std::vector<int> ids;
  for (const auto& o : scene.objects) {
    PLGA_CHECK(o.id > 0 && o.id < 256, "object ids are 1..255, as in segmentation images");
    if (std::binary_search(wanted.begin(), wanted.end(), Feature{o.type, o.texture})) ids.push_back(o.id);
  }
  return instantiate_ids(segmentation, ids);
}

Mask instantiate_ids(const cv::Mat& segmentation, const std::vector<int>& ids) {
  PLGA_CHECK(segmentation.type() == CV_8UC1, "segmentation must be CV_8UC1");
  std::array<unsigned char, 256> lookup{};
  for (int id : ids)
    if (id > 0 && id < 256) lookup[static_cast<std::size_t>(id)] = 255;
  Mask mask;
  cv::LUT(segmentation, cv::Mat(1, 256, CV_8UC1, lookup.data()), mask.full);
  // area averaging then any coverage: deterministic, and a thin object (a knife, a banana) never vanishes
  cv::Mat area;
  cv::resize(mask.full, area, cv::Size(kMaskCols, kMaskRows), 0, 0, cv::INTER_AREA);
  cv::threshold(area, mask.small, 0, 255, cv::THRESH_BINARY);
  return mask;
}

}  // namespace plga::perception
