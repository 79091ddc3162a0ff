#pragma once
// Value types shared by every module. Units: metres, radians, seconds; world frame z up, table top at z = 0.
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace plga {

/// A position and an orientation in the world frame.
struct Pose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< m
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

/// A pose on the table plane: the form every action takes.
struct PlanarPose {
  double x = 0.0;    ///< m
  double y = 0.0;    ///< m
  double yaw = 0.0;  ///< rad, about world z
};

/// One perceivable feature: an object type with a texture, e.g. ("tomato", "red").
struct Feature {
  std::string type;
  std::string texture;
  auto operator<=>(const Feature&) const = default;
};
using FeatureSet = std::vector<Feature>;  ///< kept sorted and unique by the functions that build it

/// One object placed in a scene. `role` is the scenario's ground truth (target, goal, other, distractor):
/// only envs and the oracle read it; policies and language models never see it.
struct ObjectSpec {
  int id = 0;  ///< 1-based; 0 is the table in segmentation images
  std::string type;
  std::string texture;
  std::string role;
  int slot = 0;  ///< discrete location it was drawn at (1-based), 0 if placed freely
  Pose pose;     ///< pose of the body origin: centre of its footprint, on the table
  int on = 0;    ///< id of the object it stands on (a bowl on a drying rack), 0 for the table; the
                 ///< world lifts it onto that object, the top-down picture does not need the height
};

/// An initial state: the objects and the context it was sampled from.
struct Scene {
  std::string context;
  std::vector<ObjectSpec> objects;
  const ObjectSpec* find_role(const std::string& role) const;
};

/// What a policy outputs. Pick-and-place: [pick, place]. Sweep: the waypoints of the path.
struct Action {
  std::vector<PlanarPose> waypoints;
};

/// Euclidean distance between two actions' waypoint positions (x, y of every waypoint, in order), m: the
/// trajectory distance Delta detection compares with kappa. Actions of different lengths are infinitely apart.
double action_distance(const Action& a, const Action& b);

/// The executed effector path, sampled every `sample_every` physics steps, and the steps it took.
struct Trajectory {
  std::vector<Eigen::Vector3d> effector;  ///< m
  int steps = 0;
  int sample_every = 1;
};

/// An oracle demonstration: initial scene, command, action taken and what physically happened.
struct Demo {
  int index = 0;
  Scene scene;
  std::string language;
  Action action;
  Trajectory trajectory;
  std::vector<Pose> final_poses;  ///< one per scene object, after execution
  bool success = false;
  std::string outcome;  ///< why it failed, or "ok"
};

double yaw_of(const Eigen::Quaterniond& q);
Eigen::Quaterniond quat_from_yaw(double yaw);

nlohmann::json to_json(const Pose& pose);
nlohmann::json to_json(const PlanarPose& pose);
nlohmann::json to_json(const ObjectSpec& object);
nlohmann::json to_json(const Scene& scene);
nlohmann::json to_json(const Action& action);
nlohmann::json to_json(const Trajectory& trajectory);
nlohmann::json to_json(const Demo& demo);

/// Sort and deduplicate a feature set.
FeatureSet normalized(FeatureSet features);

}  // namespace plga
