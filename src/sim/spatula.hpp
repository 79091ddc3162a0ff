#pragma once
// The sweeping effector: a flat pusher with short side walls (a U seen from above) that is lowered to just
// above the table behind the first point of a path and pushed along it, so that whatever sits in front of
// it follows the path. Kinematic: it pushes bodies, bodies never push it. Every phase is bounded by steps.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/types.hpp"
#include "sim/world.hpp"

namespace plga::sim {

struct SweepResult {
  std::string outcome = "ok";  ///< "ok" or what went wrong
  std::vector<int> touched;    ///< watched bodies the pusher touched at some step, in body order
  Trajectory trajectory;       ///< the pusher's front point
};

class Spatula {
 public:
  /// Distance from the pusher's face to the path point it drives (where a pushed body's centre rides).
  static constexpr double kLead = 0.03;
  /// Half the pusher's width, side walls included.
  static constexpr double kHalfWidth = 0.058;
  /// Farthest point of the pusher from the path point it drives: the clearance a path needs from anything
  /// it must not touch, turning included.
  static double reach();

  explicit Spatula(World& world);
  ~Spatula();
  Spatula(const Spatula&) = delete;
  Spatula& operator=(const Spatula&) = delete;

  /// Push along `path` (xy points for the pushed bodies' centre, at least two); `watch` lists bodies whose
  /// touching is checked at every physics step.
  SweepResult sweep(const std::vector<Eigen::Vector2d>& path, const std::vector<int>& watch);

 private:
  void place(const Eigen::Vector3d& front, double heading);
  void step(const std::vector<int>& watch, SweepResult& result);

  World& world_;
  Eigen::Vector3d front_ = Eigen::Vector3d::Zero();
  double heading_ = 0.0;
  std::vector<bool> touched_;
  struct Parts;
  std::unique_ptr<Parts> parts_;
};

}  // namespace plga::sim
