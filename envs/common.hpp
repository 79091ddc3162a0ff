#pragma once
// Small helpers the task families share.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "config/catalog.hpp"
#include "config/scenario.hpp"
#include "core/types.hpp"
#include "envs/env.hpp"

namespace plga::envs {

/// Where suction can hold a body: the centre of its highest part (a ring or a tray has no top in the middle).
Eigen::Vector2d grasp_point(const TypeSpec& type, const Pose& pose);

/// Pick `object` where suction holds it and put it down with its centre (not the suction point) on
/// `destination`, keeping its yaw.
Action carry(const Catalog& catalog, const ObjectSpec& object, const Eigen::Vector2d& destination);

/// Indices of the scene's objects with `role`, in scene order.
std::vector<int> with_role(const Scene& scene, const std::string& role);

/// True when the xy point lies inside the object's footprint rectangle (its type's extent, rotated with it).
bool inside_footprint(const Eigen::Vector2d& point, const TypeSpec& type, const Pose& pose, double margin = 0.0);

/// Length of the polyline through the waypoints' xy, m.
double path_length(const Action& action);

/// The regress head of the pick-and-place families: the paper's 12 numbers, pick position (x, y), pick
/// quaternion, place position, place quaternion (rotations about z only).
class PoseActionEnv : public Env {
 public:
  int action_dim() const override { return 12; }
  std::vector<float> encode(const Action& action) const override;
  Action decode(const std::vector<float>& values) const override;
};

/// The thing (index into things(scene)) holding object `index`.
int thing_of(const std::vector<std::vector<int>>& things, int index);
/// The centre of a thing's bodies, m.
Eigen::Vector2d centre_of(const Scene& scene, const std::vector<int>& thing);

/// "0.123": a length, speed or ratio in messages, three decimals.
std::string fixed3(double v);

}  // namespace plga::envs

namespace plga::envs {

/// What a family allows of one role, per context: how many objects (rules; a cluster counts once), whether
/// the object must be able to move, whether it may come as a cluster (count > 1).
struct RoleRule {
  std::string role;
  int min = 0, max = 1000;
  bool movable = false;
  bool cluster = false;
};

/// UserError (file:line:col) for the first context of `scenario` that breaks `rules`; roles not listed
/// are refused by name.
void check_roles(const Scenario& scenario, const Catalog& catalog, const std::vector<RoleRule>& rules);

}  // namespace plga::envs
