#include "envs/env.hpp"

#include <map>
#include <tuple>

namespace plga::envs {

std::vector<std::vector<int>> things(const Scene& scene) {
  // the bodies of a cluster share their slot, type and texture (free objects are never clusters)
  std::vector<std::vector<int>> out;
  std::map<std::tuple<int, std::string, std::string>, std::size_t> cluster;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const ObjectSpec& o = scene.objects[i];
    const auto key = std::make_tuple(o.slot, o.type, o.texture);
    if (o.slot != 0 && o.on == 0) {
      if (const auto it = cluster.find(key); it != cluster.end()) {
        out[it->second].push_back(static_cast<int>(i));
        continue;
      }
      cluster[key] = out.size();
    }
    out.push_back({static_cast<int>(i)});
  }
  return out;
}

}  // namespace plga::envs
