#include "perception/captioner.hpp"

#include <cmath>
#include <map>

#include "core/error.hpp"

namespace plga::perception {

FeatureSet SceneCaption::features() const {
  FeatureSet out;
  for (const auto& o : objects) out.push_back({o.type, o.texture});
  return normalized(out);
}

SceneCaption caption(const cv::Mat& segmentation, const Scene& scene, const render::Camera& camera) {
  PLGA_CHECK(segmentation.type() == CV_8UC1, "segmentation must be CV_8UC1");
  struct Sum {
    long long pixels = 0;
    double column = 0, row = 0;
  };
  std::map<int, Sum> sums;
  for (int r = 0; r < segmentation.rows; ++r) {
    const unsigned char* row = segmentation.ptr<unsigned char>(r);
    for (int c = 0; c < segmentation.cols; ++c) {
      if (!row[c]) continue;
      Sum& s = sums[row[c]];
      ++s.pixels;
      s.column += c + 0.5;
      s.row += r + 0.5;
    }
  }
  SceneCaption out;
  for (const auto& object : scene.objects) {
    const auto it = sums.find(object.id);
    if (it == sums.end()) continue;  // fully hidden: the captioner cannot know it is there
    const Sum& s = it->second;
    Caption c;
    c.id = object.id;
    c.type = object.type;
    c.texture = object.texture;
    c.pixels = static_cast<int>(s.pixels);
    c.centroid_px = {s.column / double(s.pixels), s.row / double(s.pixels)};
    c.centroid_world = camera.world_of(c.centroid_px.x(), c.centroid_px.y());
    out.objects.push_back(c);
  }
  return out;
}

nlohmann::json to_json(const SceneCaption& caption) {
  auto r4 = [](double v) { return std::round(v * 1e4) / 1e4; };
  nlohmann::json objects = nlohmann::json::array();
  for (const auto& o : caption.objects)
    objects.push_back({{"id", o.id},
                       {"type", o.type},
                       {"texture", o.texture},
                       {"pixels", o.pixels},
                       {"centroid_px", {r4(o.centroid_px.x()), r4(o.centroid_px.y())}},
                       {"centroid_xy", {r4(o.centroid_world.x()), r4(o.centroid_world.y())}}});
  nlohmann::json features = nlohmann::json::array();
  for (const auto& f : caption.features()) features.push_back({f.type, f.texture});
  return {{"features", features}, {"objects", objects}};
}

std::vector<std::string> phrases(const SceneCaption& caption, const Workspace& w) {
  std::vector<std::string> out;
  for (const auto& o : caption.objects) {
    const double fx = (o.centroid_world.x() - w.x_min) / (w.x_max - w.x_min);
    const double fy = (o.centroid_world.y() - w.y_min) / (w.y_max - w.y_min);
    const char* depth = fx < 1.0 / 3 ? "near" : fx < 2.0 / 3 ? "middle" : "far";
    const char* side = fy > 2.0 / 3 ? "left" : fy > 1.0 / 3 ? "centre" : "right";
    out.push_back(o.texture + " " + o.type + " (" + depth + " " + side + ")");
  }
  return out;
}

}  // namespace plga::perception
