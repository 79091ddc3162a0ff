#pragma once
// A Bullet world of the VIMA tabletop. Bodies come from catalog types; poses in and out are footprint
// poses (origin at the centre of the footprint, on the table), whatever Bullet uses internally.
// One World per episode: nothing carries over between episodes, which keeps runs reproducible.
#include <cstdint>
#include <memory>
#include <vector>

#include "config/catalog.hpp"
#include "config/settings.hpp"
#include "core/types.hpp"

class btRigidBody;
class btCollisionObject;
class btDiscreteDynamicsWorld;

namespace plga::sim {

struct BulletParts;  // the Bullet objects, kept out of this header

/// normal: as the catalog says. scenery: never moves and nothing collides with it (the flat things a
/// spatula sweeps over); contacts with it are still detected by touching().
enum class BodyKind { normal, scenery };

class World {
 public:
  World(const Catalog& catalog, const SimSettings& settings);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Add one object at its footprint pose; returns its body index (0-based, in order of adding).
  int add(const TypeSpec& type, const Pose& footprint, BodyKind kind = BodyKind::normal);
  /// Add every object of a scene, in order; body i is scene.objects[i]. An object standing on another
  /// (ObjectSpec::on) is lifted onto it (resting_pose).
  void add_scene(const Scene& scene);

  /// Advance `n` physics steps of settings.timestep.
  void step(int n = 1);
  int steps_taken() const { return steps_; }

  int body_count() const;
  Pose pose(int body) const;  ///< footprint pose
  Eigen::Vector3d linear_velocity(int body) const;
  bool is_fixture(int body) const;
  /// Lowest point of the body above the table, m.
  double bottom_height(int body) const;

  /// Bodies touching `body` now (contact distance below 1 mm); -1 stands for the table.
  std::vector<int> contacts_of(const btRigidBody* body) const;
  std::vector<int> contacts_of(int body) const;
  /// True when `probe` overlaps `body` now: a direct narrow-phase test, so it also works for pairs Bullet
  /// never collides (kinematic against static or scenery).
  bool touching(btCollisionObject* probe, int body, double within = 0.001) const;
  /// The same between two bodies of the world (-1: the table), `within` metres.
  bool touching(int a, int b, double within) const;

  /// Height of the highest top surface whose bounding box overlaps the xy rectangle [lo, hi], the table
  /// counting as 0; `ignore` is left out (the held body). Used to slow down before touching.
  double surface_below(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, int ignore = -1) const;
  /// The xy bounding rectangle of a body.
  std::pair<Eigen::Vector2d, Eigen::Vector2d> footprint_box(int body) const;

  /// True when every dynamic body moves slower than `speed`.
  bool at_rest(double speed) const;

  /// 64-bit hash of every body's position and orientation bits: equal hashes mean an identical state.
  std::uint64_t state_hash() const;

  const SimSettings& settings() const { return settings_; }
  btDiscreteDynamicsWorld& bullet();
  btRigidBody* rigid_body(int body) const;
  /// Body index of a Bullet body, -1 for the table, -2 for anything else (the effector).
  int index_of(const btRigidBody* body) const;

 private:
  const Catalog& catalog_;
  SimSettings settings_;
  std::unique_ptr<BulletParts> bt_;
  int steps_ = 0;
};

}  // namespace plga::sim
