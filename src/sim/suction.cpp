#include "sim/suction.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <btBulletDynamicsCommon.h>

namespace plga::sim {

namespace {
constexpr double kTipRadius = 0.008;     // m
constexpr double kTipHalfLength = 0.03;  // m
}  // namespace

struct Suction::Parts {
  btCylinderShapeZ shape{btVector3(btScalar(kTipRadius), btScalar(kTipRadius), btScalar(kTipHalfLength))};
  btDefaultMotionState motion;
  std::unique_ptr<btRigidBody> body;
  std::unique_ptr<btTypedConstraint> grip;
};

Suction::Suction(World& world, double x, double y, double yaw)
    : world_(world), tip_(x, y, world.settings().carry_height), yaw_(yaw), parts_(std::make_unique<Parts>()) {
  btRigidBody::btRigidBodyConstructionInfo info(0, &parts_->motion, &parts_->shape);
  parts_->body = std::make_unique<btRigidBody>(info);
  // the tip senses contacts but never pushes: a body it releases is not kicked away by the overlap
  parts_->body->setCollisionFlags(parts_->body->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT |
                                  btCollisionObject::CF_NO_CONTACT_RESPONSE);
  parts_->body->setActivationState(DISABLE_DEACTIVATION);
  place_body();
  world_.bullet().addRigidBody(parts_->body.get());
}

Suction::~Suction() {
  release();
  world_.bullet().removeRigidBody(parts_->body.get());
}

void Suction::place_body() {
  btTransform t;
  t.setOrigin(btVector3(btScalar(tip_.x()), btScalar(tip_.y()), btScalar(tip_.z() + kTipHalfLength)));
  t.setRotation(btQuaternion(btVector3(0, 0, 1), btScalar(yaw_)));
  parts_->motion.setWorldTransform(t);
  parts_->body->setWorldTransform(t);
}

void Suction::attach(int body) {
  btRigidBody* object = world_.rigid_body(body);
  // hold the body where it touched: the constraint keeps today's relative transform
  const btTransform frame_in_tip = parts_->body->getWorldTransform().inverse() * object->getWorldTransform();
  btTransform identity;
  identity.setIdentity();
  parts_->grip = std::make_unique<btFixedConstraint>(*parts_->body, *object, frame_in_tip, identity);
  // a stiff hold: the default error reduction lets a carried body lag and swing behind the tip
  for (int axis = 0; axis < 6; ++axis) {
    parts_->grip->setParam(BT_CONSTRAINT_STOP_ERP, 0.9f, axis);
    parts_->grip->setParam(BT_CONSTRAINT_STOP_CFM, 0.0f, axis);
  }
  world_.bullet().addConstraint(parts_->grip.get(), true);
  held_ = body;
}

void Suction::release() {
  if (!parts_->grip) return;
  world_.bullet().removeConstraint(parts_->grip.get());
  parts_->grip.reset();
  held_ = -1;
}

template <class Touched>
Suction::Stop Suction::move(const Eigen::Vector3d& target, double yaw, double speed, Touched touched,
                            Trajectory& path) {
  const auto& s = world_.settings();
  const double dt = s.timestep;
  double v = 0.0;  // speed along the path: ramps up and down so a held body does not swing
  for (int i = 0; i < s.max_phase_steps; ++i) {
    const Eigen::Vector3d gap = target - tip_;
    const double turn = std::remainder(yaw - yaw_, 2.0 * std::numbers::pi);
    if (gap.norm() < 1e-9 && std::abs(turn) < 1e-9) return Stop::reached;
    v = std::min({speed, v + s.acceleration * dt, std::sqrt(2.0 * s.acceleration * gap.norm()) + s.acceleration * dt});
    const double step_length = v * dt;
    tip_ += gap.norm() <= step_length ? gap : Eigen::Vector3d(gap.normalized() * step_length);
    const double step_turn = s.turn_speed * dt;
    yaw_ += std::clamp(turn, -step_turn, step_turn);
    place_body();
    world_.step();
    ++path.steps;
    if (path.steps % s.sample_every == 0) path.effector.push_back(tip_);
    if (touched()) return Stop::touched;
  }
  return Stop::budget;
}

void Suction::hold_still(Trajectory& path) {
  const auto& s = world_.settings();
  for (int i = 0; i < s.settle_steps; ++i) {
    const btRigidBody* body = world_.rigid_body(held_);
    if (body->getAngularVelocity().length() < 0.05 && body->getLinearVelocity().length() < s.rest_speed) return;
    world_.step();
    ++path.steps;
    if (path.steps % s.sample_every == 0) path.effector.push_back(tip_);
  }
}

PickPlaceResult Suction::pick_and_place(const PlanarPose& pick, const PlanarPose& place) {
  const auto& s = world_.settings();
  PickPlaceResult result;
  Trajectory& path = result.trajectory;
  path.sample_every = s.sample_every;
  path.effector.push_back(tip_);
  auto never = [] { return false; };
  auto finish = [&](std::string outcome) {
    result.outcome = std::move(outcome);
    if (path.effector.back() != tip_) path.effector.push_back(tip_);
    return result;
  };

  // go to the pick pose at carry height
  if (move({pick.x, pick.y, s.carry_height}, pick.yaw, s.move_speed, never, path) == Stop::budget)
    return finish("could not reach the pick pose");

  // descend until the tip touches a body that can move
  int touched_body = -1;
  auto tip_touches = [&] {
    for (int b : world_.contacts_of(parts_->body.get()))
      if (b >= 0 && !world_.is_fixture(b)) {
        touched_body = b;
        return true;
      }
    return false;
  };
  // fast to just above the highest surface under the tip, then slowly until touching
  const Eigen::Vector2d at(pick.x, pick.y);
  const double above = world_.surface_below(at, at) + s.approach_gap;
  Stop down = move({pick.x, pick.y, std::max(above, s.lowest_tip)}, pick.yaw, s.descend_speed, tip_touches, path);
  if (down != Stop::touched) down = move({pick.x, pick.y, s.lowest_tip}, pick.yaw, s.touch_speed, tip_touches, path);
  if (down != Stop::touched) {
    move({pick.x, pick.y, s.carry_height}, pick.yaw, s.lift_speed, never, path);
    return finish("nothing graspable under the pick pose");
  }
  attach(touched_body);
  result.grasped = touched_body;

  // lift, carry, turn
  move({pick.x, pick.y, s.carry_height}, yaw_, s.lift_speed, never, path);
  if (move({place.x, place.y, s.carry_height}, place.yaw, s.move_speed, never, path) == Stop::budget)
    return finish("could not reach the place pose");

  hold_still(path);

  // lower until the held body touches anything but the tip
  auto held_touches = [&] {
    for (int b : world_.contacts_of(held_))
      if (b != -2) return true;
    return false;
  };
  const auto [lo, hi] = world_.footprint_box(held_);
  const double hang = tip_.z() - world_.bottom_height(held_);  // tip height above the held body's bottom
  const double landing = world_.surface_below(lo, hi, held_) + s.approach_gap + hang;
  Stop landed = move({place.x, place.y, landing}, place.yaw, s.descend_speed, held_touches, path);
  if (landed != Stop::touched) move({place.x, place.y, s.lowest_tip}, place.yaw, s.touch_speed, held_touches, path);
  release();
  result.released = true;
  move({place.x, place.y, s.carry_height}, place.yaw, s.lift_speed, never, path);

  // let the bodies come to rest
  for (int i = 0; i < s.settle_steps && !world_.at_rest(s.rest_speed); ++i) {
    world_.step();
    ++path.steps;
  }
  return finish("ok");
}

}  // namespace plga::sim
