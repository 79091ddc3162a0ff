#include "render/image_io.hpp"

#include <cmath>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"
#include "core/io.hpp"

namespace plga::render {

void write_png(const std::filesystem::path& path, const cv::Mat& image) {
  // a fresh buffer: converting into a header that shares `image`'s pixels would swap the caller's channels
  cv::Mat stored;
  if (image.type() == CV_8UC3)
    cv::cvtColor(image, stored, cv::COLOR_RGB2BGR);
  else
    stored = image;
  PLGA_CHECK(stored.type() == CV_8UC3 || stored.type() == CV_8UC1, "write_png takes 8-bit RGB or grey images");
  std::vector<unsigned char> bytes;
  if (!cv::imencode(".png", stored, bytes)) throw UserError("cannot encode PNG for '" + path.string() + "'");
  write_file_atomic(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

cv::Mat read_png(const std::filesystem::path& path) {
  cv::Mat image = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  if (image.empty()) throw UserError("image '" + path.string() + "' cannot be read");
  if (image.type() == CV_8UC3) cv::cvtColor(image, image, cv::COLOR_BGR2RGB);
  return image;
}

cv::Mat colorize_segmentation(const cv::Mat& ids) {
  cv::Mat out(ids.size(), CV_8UC3, cv::Scalar(0, 0, 0));
  for (int r = 0; r < ids.rows; ++r)
    for (int c = 0; c < ids.cols; ++c) {
      const unsigned id = ids.at<unsigned char>(r, c);
      if (!id) continue;
      // golden-ratio hue steps keep neighbouring ids apart
      const double hue = std::fmod(id * 0.618033988749895, 1.0) * 180.0;
      cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(hue, 200, 240)), rgb;
      cv::cvtColor(hsv, rgb, cv::COLOR_HSV2RGB);
      out.at<cv::Vec3b>(r, c) = rgb.at<cv::Vec3b>(0, 0);
    }
  return out;
}

}  // namespace plga::render
