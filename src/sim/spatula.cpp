#include "sim/spatula.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <btBulletDynamicsCommon.h>

namespace plga::sim {

namespace {
constexpr double kFace = 0.012;       // m, pusher plate thickness along the push
constexpr double kWall = 0.05;        // m, side wall length ahead of the face
constexpr double kHeight = 0.03;      // m
constexpr double kClearance = 0.002;  // m, gap under the pusher
constexpr double kPushSpeed = 0.25;   // m/s, slow enough that pushed bodies stay in front
constexpr double kTurnSpeed = 1.5;    // rad/s, turning about the driven point at a corner
constexpr double kBehind = 0.04;      // m, how far behind the first point the pusher comes down
}  // namespace

struct Spatula::Parts {
  btBoxShape face{btVector3(btScalar(kFace / 2), btScalar(Spatula::kHalfWidth), btScalar(kHeight / 2))};
  btBoxShape wall{btVector3(btScalar(kWall / 2), btScalar(0.004), btScalar(kHeight / 2))};
  btCompoundShape shape;
  btDefaultMotionState motion;
  std::unique_ptr<btRigidBody> body;
};

double Spatula::reach() {
  // the back corners of the plate, seen from the driven point
  return std::hypot(kLead + kFace, kHalfWidth);
}

Spatula::Spatula(World& world) : world_(world), parts_(std::make_unique<Parts>()) {
  // body frame: origin at the face's front centre, x along the push, z up from the pusher's middle
  btTransform t;
  t.setIdentity();
  t.setOrigin(btVector3(btScalar(-kFace / 2), 0, 0));
  parts_->shape.addChildShape(t, &parts_->face);
  for (double side : {-1.0, 1.0}) {
    t.setOrigin(btVector3(btScalar(kWall / 2), btScalar(side * (kHalfWidth - 0.004)), 0));
    parts_->shape.addChildShape(t, &parts_->wall);
  }
  btRigidBody::btRigidBodyConstructionInfo info(0, &parts_->motion, &parts_->shape);
  info.m_friction = 0.3f;
  parts_->body = std::make_unique<btRigidBody>(info);
  parts_->body->setCollisionFlags(parts_->body->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
  parts_->body->setActivationState(DISABLE_DEACTIVATION);
  front_ = {0.5, 0.0, world.settings().carry_height};  // parked above the table until a sweep starts
  place(front_, 0.0);
  world_.bullet().addRigidBody(parts_->body.get());
}

Spatula::~Spatula() { world_.bullet().removeRigidBody(parts_->body.get()); }

void Spatula::place(const Eigen::Vector3d& front, double heading) {
  front_ = front;
  heading_ = heading;
  const Eigen::Vector2d dir(std::cos(heading), std::sin(heading));
  const Eigen::Vector2d face = front.head<2>() - kLead * dir;
  btTransform t;
  t.setOrigin(btVector3(btScalar(face.x()), btScalar(face.y()), btScalar(front.z() + kHeight / 2)));
  t.setRotation(btQuaternion(btVector3(0, 0, 1), btScalar(heading)));
  parts_->motion.setWorldTransform(t);
  parts_->body->setWorldTransform(t);
}

void Spatula::step(const std::vector<int>& watch, SweepResult& result) {
  world_.step();
  Trajectory& path = result.trajectory;
  ++path.steps;
  if (path.steps % world_.settings().sample_every == 0) path.effector.push_back(front_);
  for (std::size_t i = 0; i < watch.size(); ++i)
    if (!touched_[i] && world_.touching(parts_->body.get(), watch[i])) touched_[i] = true;
}

SweepResult Spatula::sweep(const std::vector<Eigen::Vector2d>& path, const std::vector<int>& watch) {
  const auto& s = world_.settings();
  const double dt = s.timestep;
  SweepResult result;
  result.trajectory.sample_every = s.sample_every;
  touched_.assign(watch.size(), false);
  auto finish = [&](std::string outcome) {
    result.outcome = std::move(outcome);
    for (std::size_t i = 0; i < watch.size(); ++i)
      if (touched_[i]) result.touched.push_back(watch[i]);
    if (result.trajectory.effector.empty() || result.trajectory.effector.back() != front_)
      result.trajectory.effector.push_back(front_);
    return result;
  };
  if (path.size() < 2) return finish("a sweep path needs at least 2 points, got " + std::to_string(path.size()));

  // straight towards `to` (heading fixed), or on the spot towards `heading`, one step at a time
  int budget = s.max_phase_steps * static_cast<int>(path.size() + 2);
  auto go = [&](const Eigen::Vector3d& to, double speed) {
    while ((to - front_).norm() > 1e-9) {
      if (--budget < 0) return false;
      const Eigen::Vector3d gap = to - front_;
      const double len = speed * dt;
      place(gap.norm() <= len ? to : Eigen::Vector3d(front_ + gap.normalized() * len), heading_);
      step(watch, result);
    }
    return true;
  };
  auto turn = [&](double heading) {
    for (;;) {
      const double left = std::remainder(heading - heading_, 2.0 * std::numbers::pi);
      if (std::abs(left) < 1e-9) return true;
      if (--budget < 0) return false;
      const double max = kTurnSpeed * dt;
      place(front_, heading_ + std::clamp(left, -max, max));
      step(watch, result);
    }
  };

  const double low = kClearance;
  Eigen::Vector2d first = path[1] - path[0];
  std::size_t k = 1;
  while (first.norm() < 1e-9 && ++k < path.size()) first = path[k] - path[0];
  if (first.norm() < 1e-9) return finish("a sweep path needs two distinct points");
  const Eigen::Vector2d start = path[0] - kBehind * first.normalized();
  place({start.x(), start.y(), s.carry_height}, std::atan2(first.y(), first.x()));
  result.trajectory.effector.push_back(front_);
  if (!go({start.x(), start.y(), low}, s.descend_speed)) return finish("the spatula did not reach the table");

  for (std::size_t i = 0; i < path.size(); ++i) {
    const Eigen::Vector2d seg = path[i] - front_.head<2>();
    if (seg.norm() < 1e-6) continue;
    if (!turn(std::atan2(seg.y(), seg.x()))) return finish("the spatula ran out of steps turning");
    if (!go({path[i].x(), path[i].y(), low}, kPushSpeed)) return finish("the spatula ran out of steps pushing");
  }
  // back off a little so nothing is wedged, lift, let the bodies settle
  const Eigen::Vector2d back = front_.head<2>() - 0.02 * Eigen::Vector2d(std::cos(heading_), std::sin(heading_));
  if (!go({back.x(), back.y(), low}, kPushSpeed) || !go({back.x(), back.y(), s.carry_height}, s.lift_speed))
    return finish("the spatula ran out of steps lifting");
  for (int i = 0; i < s.settle_steps && !world_.at_rest(s.rest_speed); ++i) step(watch, result);
  return finish("ok");
}

}  // namespace plga::sim
