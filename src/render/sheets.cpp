#include "render/sheets.hpp"

#include <opencv2/imgproc.hpp>

#include "core/error.hpp"

namespace plga::render {

cv::Mat draw_action(const cv::Mat& rgb, const Camera& camera, const Action& action, const Trajectory* executed,
                    int scale) {
  cv::Mat out;
  cv::resize(rgb, out, cv::Size(), scale, scale, cv::INTER_NEAREST);
  auto at = [&](double x, double y) {
    const Eigen::Vector2d p = camera.pixel_of(x, y) * scale;
    return cv::Point(int(std::lround(p.x())), int(std::lround(p.y())));
  };
  if (executed && executed->effector.size() > 1) {
    std::vector<cv::Point> path;
    for (const auto& p : executed->effector) path.push_back(at(p.x(), p.y()));
    cv::polylines(out, path, false, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  }
  const cv::Scalar pick_color(0, 255, 255), place_color(255, 0, 255);
  for (std::size_t i = 0; i < action.waypoints.size(); ++i) {
    const cv::Point p = at(action.waypoints[i].x, action.waypoints[i].y);
    const int r = 3 * scale;
    if (i == 0) {
      cv::circle(out, p, r, pick_color, 2, cv::LINE_AA);
    } else {
      cv::line(out, p + cv::Point(-r, -r), p + cv::Point(r, r), place_color, 2, cv::LINE_AA);
      cv::line(out, p + cv::Point(-r, r), p + cv::Point(r, -r), place_color, 2, cv::LINE_AA);
    }
  }
  return out;
}

cv::Mat contact_sheet(const std::vector<cv::Mat>& tiles, const std::vector<std::string>& captions, int columns) {
  PLGA_CHECK(!tiles.empty() && tiles.size() == captions.size() && columns > 0, "contact sheet needs captioned tiles");
  const int w = tiles.front().cols, h = tiles.front().rows, strip = 22, pad = 4;
  const int n = static_cast<int>(tiles.size());
  const int rows = (n + columns - 1) / columns;
  cv::Mat sheet(rows * (h + strip + pad) + pad, columns * (w + pad) + pad, CV_8UC3, cv::Scalar(24, 24, 24));
  for (int i = 0; i < n; ++i) {
    PLGA_CHECK(tiles[i].cols == w && tiles[i].rows == h && tiles[i].type() == CV_8UC3, "tiles must match");
    const int x = pad + (i % columns) * (w + pad), y = pad + (i / columns) * (h + strip + pad);
    cv::putText(sheet, captions[i], cv::Point(x + 2, y + 15), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(235, 235, 235),
                1, cv::LINE_AA);
    tiles[i].copyTo(sheet(cv::Rect(x, y + strip, w, h)));
  }
  return sheet;
}

}  // namespace plga::render
