#include "harness/observe.hpp"

#include "abstraction/relevance.hpp"

namespace plga::harness {

Observation observe(render::Renderer& renderer, const Scene& scene, const Workspace& workspace) {
  const render::Frame frame = renderer.render(scene);
  Observation o;
  o.rgb = frame.rgb;
  o.segmentation = frame.segmentation;
  o.caption = perception::caption(frame.segmentation, scene, renderer.camera());
  o.phrases = perception::phrases(o.caption, workspace);
  return o;
}

std::pair<std::vector<std::string>, std::vector<std::string>> seen_candidates(const std::vector<Observation>& seen) {
  std::vector<FeatureSet> sets;
  for (const auto& o : seen) sets.push_back(o.caption.features());
  return abstraction::candidates(sets);
}

std::vector<std::pair<Feature, PlanarPose>> things_of(const Scene& scene) {
  std::vector<std::pair<Feature, PlanarPose>> out;
  for (const auto& o : scene.objects)
    out.push_back({Feature{o.type, o.texture}, PlanarPose{o.pose.position.x(), o.pose.position.y(), 0.0}});
  return out;
}

}  // namespace plga::harness
