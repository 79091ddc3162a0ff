#include "perception/observe.hpp"

namespace plga::perception {

Observation observe(render::Renderer& renderer, const Scene& scene, const Workspace& workspace) {
  const render::Frame frame = renderer.render(scene);
  Observation o;
  o.rgb = frame.rgb;
  o.segmentation = frame.segmentation;
  o.caption = caption(frame.segmentation, scene, renderer.camera());
  o.phrases = phrases(o.caption, workspace);
  return o;
}

std::vector<std::pair<Feature, PlanarPose>> things_of(const Scene& scene) {
  std::vector<std::pair<Feature, PlanarPose>> out;
  for (const auto& o : scene.objects)
    out.push_back({Feature{o.type, o.texture}, PlanarPose{o.pose.position.x(), o.pose.position.y(), 0.0}});
  return out;
}

}  // namespace plga::perception
