#pragma once
// PNG output (atomic, via OpenCV) and views for people.
#include <filesystem>

#include <opencv2/core.hpp>

namespace plga::render {

/// Write an image to PNG atomically. RGB (CV_8UC3, R-G-B order) or grey (CV_8UC1).
void write_png(const std::filesystem::path& path, const cv::Mat& image);
/// Read a PNG as RGB (CV_8UC3) or grey, as stored.
cv::Mat read_png(const std::filesystem::path& path);
/// A segmentation image with every id in a distinct colour (0 stays black), for looking at.
cv::Mat colorize_segmentation(const cv::Mat& ids);

}  // namespace plga::render
