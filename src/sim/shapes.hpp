#pragma once
// Bullet collision shapes from catalog parts.
#include <memory>
#include <vector>

#include <btBulletCollisionCommon.h>

#include "config/catalog.hpp"

namespace plga::sim {

/// A compound of the type's parts, with its origin at the body's centre (half-way up the extent) so that
/// Bullet's centre of mass sits inside the body. `owned` keeps the child shapes alive.
struct BodyShape {
  std::unique_ptr<btCompoundShape> compound;
  std::vector<std::unique_ptr<btCollisionShape>> owned;
  double centre_height = 0.0;  ///< m, footprint origin to body origin
};

BodyShape make_body_shape(const TypeSpec& type);

}  // namespace plga::sim
