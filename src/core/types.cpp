#include "core/types.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace plga {

const ObjectSpec* Scene::find_role(const std::string& role) const {
  for (const auto& object : objects)
    if (object.role == role) return &object;
  return nullptr;
}

double yaw_of(const Eigen::Quaterniond& q) {
  return std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()), 1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()));
}

Eigen::Quaterniond quat_from_yaw(double yaw) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
}

namespace {
// records carry 6 decimals (micrometres, microradians): enough to audit, stable to print
double r6(double v) {
  const double r = std::round(v * 1e6) / 1e6;
  return r == 0.0 ? 0.0 : r;  // no "-0"
}
}  // namespace

nlohmann::json to_json(const Pose& pose) {
  const auto& p = pose.position;
  const auto& q = pose.orientation;
  return {{"position", {r6(p.x()), r6(p.y()), r6(p.z())}},
          {"quaternion_xyzw", {r6(q.x()), r6(q.y()), r6(q.z()), r6(q.w())}}};
}

double action_distance(const Action& a, const Action& b) {
  if (a.waypoints.size() != b.waypoints.size()) return std::numeric_limits<double>::infinity();
  double sum = 0.0;
  for (std::size_t i = 0; i < a.waypoints.size(); ++i) {
    const double dx = a.waypoints[i].x - b.waypoints[i].x, dy = a.waypoints[i].y - b.waypoints[i].y;
    sum += dx * dx + dy * dy;
  }
  return std::sqrt(sum);
}

nlohmann::json to_json(const PlanarPose& pose) { return {r6(pose.x), r6(pose.y), r6(pose.yaw)}; }

nlohmann::json to_json(const ObjectSpec& object) {
  nlohmann::json out = {{"id", object.id},     {"type", object.type}, {"texture", object.texture},
                        {"role", object.role}, {"slot", object.slot}, {"pose", to_json(object.pose)}};
  if (object.on != 0) out["on"] = object.on;
  return out;
}

nlohmann::json to_json(const Scene& scene) {
  nlohmann::json objects = nlohmann::json::array();
  for (const auto& o : scene.objects) objects.push_back(to_json(o));
  return {{"context", scene.context}, {"objects", objects}};
}

nlohmann::json to_json(const Action& action) {
  nlohmann::json waypoints = nlohmann::json::array();
  for (const auto& w : action.waypoints) waypoints.push_back(to_json(w));
  return {{"waypoints_xy_yaw", waypoints}};
}

nlohmann::json to_json(const Trajectory& trajectory) {
  nlohmann::json path = nlohmann::json::array();
  for (const auto& p : trajectory.effector) path.push_back({r6(p.x()), r6(p.y()), r6(p.z())});
  return {{"steps", trajectory.steps}, {"sample_every", trajectory.sample_every}, {"effector_xyz", path}};
}

nlohmann::json to_json(const Demo& demo) {
  nlohmann::json finals = nlohmann::json::array();
  for (const auto& p : demo.final_poses) finals.push_back(to_json(p));
  return {{"index", demo.index},          {"language", demo.language},
          {"scene", to_json(demo.scene)}, {"action", to_json(demo.action)},
          {"success", demo.success},      {"outcome", demo.outcome},
          {"final_poses", finals},        {"trajectory", to_json(demo.trajectory)}};
}

FeatureSet normalized(FeatureSet features) {
  std::sort(features.begin(), features.end());
  features.erase(std::unique(features.begin(), features.end()), features.end());
  return features;
}

}  // namespace plga
