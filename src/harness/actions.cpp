#include "harness/actions.hpp"

#include <cmath>

#include "core/error.hpp"
#include "envs/sweep.hpp"

namespace plga::harness {

int action_dim(const std::string& family) {
  if (family == "sweep") return 2 * envs::SweepEnv::kPathPoints;
  PLGA_CHECK(family == "pick" || family == "place", "known families");
  return 12;
}

std::vector<float> encode_action(const std::string& family, const Action& action) {
  std::vector<float> out;
  for (const auto& w : action.waypoints) {
    out.push_back(static_cast<float>(w.x));
    out.push_back(static_cast<float>(w.y));
    if (family != "sweep") {
      out.insert(out.end(), {0.0f, 0.0f, static_cast<float>(std::sin(w.yaw / 2)), static_cast<float>(std::cos(w.yaw / 2))});
    }
  }
  PLGA_CHECK(static_cast<int>(out.size()) == action_dim(family), "an oracle action has the family's layout");
  return out;
}

Action decode_action(const std::string& family, const std::vector<float>& v) {
  PLGA_CHECK(static_cast<int>(v.size()) == action_dim(family), "a policy outputs the family's layout");
  Action a;
  const std::size_t stride = family == "sweep" ? 2 : 6;
  for (std::size_t i = 0; i + stride <= v.size(); i += stride) {
    PlanarPose p{v[i], v[i + 1], 0.0};
    if (stride == 6) p.yaw = 2.0 * std::atan2(double(v[i + 4]), double(v[i + 5]));
    a.waypoints.push_back(p);
  }
  return a;
}

}  // namespace plga::harness
