#include "envs/common.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.hpp"

namespace plga::envs {

Eigen::Vector2d grasp_point(const TypeSpec& type, const Pose& pose) {
  const PartSpec* best = &type.parts.front();
  auto top = [](const PartSpec& p) { return p.offset.z() + p.size.z() / 2; };
  for (const auto& p : type.parts) {
    const double dt = top(p) - top(*best);
    if (dt > 1e-6 || (dt > -1e-6 && p.offset.head<2>().norm() < best->offset.head<2>().norm())) best = &p;
  }
  const Eigen::Vector3d world = pose.orientation * Eigen::Vector3d(best->offset.x(), best->offset.y(), 0.0);
  return pose.position.head<2>() + world.head<2>();
}

Action carry(const Catalog& catalog, const ObjectSpec& object, const Eigen::Vector2d& destination) {
  const Eigen::Vector2d grasp = grasp_point(catalog.type(object.type), object.pose);
  const Eigen::Vector2d place = destination + (grasp - object.pose.position.head<2>());
  const double yaw = yaw_of(object.pose.orientation);
  return Action{{{grasp.x(), grasp.y(), yaw}, {place.x(), place.y(), yaw}}};
}

std::vector<int> with_role(const Scene& scene, const std::string& role) {
  std::vector<int> out;
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    if (scene.objects[i].role == role) out.push_back(static_cast<int>(i));
  return out;
}

bool inside_footprint(const Eigen::Vector2d& point, const TypeSpec& type, const Pose& pose, double margin) {
  const Eigen::Vector3d local =
      pose.orientation.inverse() * Eigen::Vector3d(point.x() - pose.position.x(), point.y() - pose.position.y(), 0.0);
  return std::abs(local.x()) <= type.extent.x() / 2 + margin && std::abs(local.y()) <= type.extent.y() / 2 + margin;
}

double path_length(const Action& action) {
  double length = 0.0;
  for (std::size_t i = 1; i < action.waypoints.size(); ++i)
    length += std::hypot(action.waypoints[i].x - action.waypoints[i - 1].x,
                         action.waypoints[i].y - action.waypoints[i - 1].y);
  return length;
}

std::vector<float> PoseActionEnv::encode(const Action& action) const {
  PLGA_CHECK(action.waypoints.size() == 2, "a pick-and-place action has two poses");
  std::vector<float> out;
  for (const auto& w : action.waypoints)
    out.insert(out.end(), {static_cast<float>(w.x), static_cast<float>(w.y), 0.0f, 0.0f,
                           static_cast<float>(std::sin(w.yaw / 2)), static_cast<float>(std::cos(w.yaw / 2))});
  return out;
}

Action PoseActionEnv::decode(const std::vector<float>& v) const {
  PLGA_CHECK(v.size() == 12, "a pick-and-place policy outputs 12 numbers");
  Action a;
  for (std::size_t i = 0; i < v.size(); i += 6)
    a.waypoints.push_back({v[i], v[i + 1], 2.0 * std::atan2(double(v[i + 4]), double(v[i + 5]))});
  return a;
}

int thing_of(const std::vector<std::vector<int>>& things, int index) {
  for (std::size_t k = 0; k < things.size(); ++k)
    if (std::find(things[k].begin(), things[k].end(), index) != things[k].end()) return static_cast<int>(k);
  PLGA_CHECK(false, "every object belongs to a thing");
  return -1;
}

Eigen::Vector2d centre_of(const Scene& scene, const std::vector<int>& thing) {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (int i : thing) c += scene.objects[static_cast<std::size_t>(i)].pose.position.head<2>();
  return c / static_cast<double>(thing.size());
}

std::string fixed3(double v) {
  std::ostringstream s;
  s.precision(3);
  s << std::fixed << v;
  return s.str();
}

}  // namespace plga::envs

namespace plga::envs {

void check_roles(const Scenario& scenario, const Catalog& catalog, const std::vector<RoleRule>& rules) {
  std::vector<std::string> allowed;
  for (const auto& r : rules) allowed.push_back(r.role);
  for (const auto* split : {&scenario.train, &scenario.test})
    for (const auto& context : *split) {
      for (const auto& object : context.objects) {
        const auto rule =
            std::find_if(rules.begin(), rules.end(), [&](const RoleRule& r) { return r.role == object.role; });
        if (rule == rules.end())
          throw UserError(object.where + ": role '" + object.role + "' has no meaning in a " + scenario.family +
                          " scenario; allowed: " + join_allowed(allowed));
        if (object.count > 1 && !rule->cluster)
          throw UserError(object.where + ": count " + std::to_string(object.count) + ": a " + scenario.family + " " +
                          object.role + " is one body; only sweep targets come as a cluster");
        if (rule->movable)
          for (const auto& t : object.types)
            if (catalog.type(t).is_fixture())
              throw UserError(object.where + ": the " + object.role + " type '" + t +
                              "' is a fixture (mass 0) and cannot be moved");
      }
      for (const auto& r : rules) {
        const auto n = std::count_if(context.objects.begin(), context.objects.end(),
                                     [&](const ObjectRule& o) { return o.role == r.role; });
        if (n < r.min || n > r.max) {
          const std::string wanted = r.min == r.max ? "exactly " + std::to_string(r.min)
                                     : n < r.min    ? "at least " + std::to_string(r.min)
                                                    : "at most " + std::to_string(r.max);
          throw UserError(context.where + ": " + scenario.family + " context '" + context.name + "' needs " + wanted +
                          " object(s) with role " + r.role + " (has " + std::to_string(n) + ")");
        }
      }
    }
}

}  // namespace plga::envs
