#pragma once
// The suction effector of Ravens and VIMA-Bench, stepped physically: a kinematic tip that descends until it
// touches a body, holds it with a fixed constraint, lifts, carries, lowers until the held body touches
// down, and releases. Every phase is bounded by a step count, never by wall-clock time.
#include <memory>
#include <string>

#include "core/types.hpp"
#include "sim/world.hpp"

class btRigidBody;
class btTypedConstraint;

namespace plga::sim {

struct PickPlaceResult {
  int grasped = -1;            ///< body index held, -1 if the pick touched nothing graspable
  bool released = false;       ///< the held body was put down and let go
  std::string outcome = "ok";  ///< "ok", or what went wrong
  Trajectory trajectory;       ///< the executed tip path
};

class Suction {
 public:
  /// Adds the effector to `world`, hovering at carry height above (x, y).
  Suction(World& world, double x, double y, double yaw);
  ~Suction();
  Suction(const Suction&) = delete;
  Suction& operator=(const Suction&) = delete;

  /// Run one pick-and-place primitive; returns what happened and the tip path.
  PickPlaceResult pick_and_place(const PlanarPose& pick, const PlanarPose& place);

  Eigen::Vector3d tip() const { return tip_; }
  double yaw() const { return yaw_; }

 private:
  enum class Stop { reached, touched, budget };
  /// Move the tip towards `target` (and `yaw`) at `speed`, one step at a time; stop early when `touched`
  /// returns true.
  template <class Touched>
  Stop move(const Eigen::Vector3d& target, double yaw, double speed, Touched touched, Trajectory& path);
  /// Keep the tip still until the held body stops swinging (bounded by settle_steps).
  void hold_still(Trajectory& path);
  void place_body();
  void attach(int body);
  void release();

  World& world_;
  Eigen::Vector3d tip_;
  double yaw_;
  int held_ = -1;
  struct Parts;
  std::unique_ptr<Parts> parts_;
};

}  // namespace plga::sim
