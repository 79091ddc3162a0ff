#include "sim/world.hpp"

#include <algorithm>
#include <cstring>

#include <btBulletDynamicsCommon.h>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "sim/shapes.hpp"

namespace plga::sim {

struct BulletParts {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};

  std::unique_ptr<btStaticPlaneShape> table_shape;
  std::unique_ptr<btRigidBody> table;

  struct Body {
    BodyShape shape;
    std::unique_ptr<btDefaultMotionState> motion;
    std::unique_ptr<btRigidBody> body;
    bool fixture = false;
  };
  std::vector<Body> bodies;

  ~BulletParts() {
    for (auto& b : bodies) world.removeRigidBody(b.body.get());
    if (table) world.removeRigidBody(table.get());
  }
};

namespace {
btTransform to_bullet(const Pose& p, double lift) {
  btTransform t;
  t.setOrigin(btVector3(btScalar(p.position.x()), btScalar(p.position.y()), btScalar(p.position.z() + lift)));
  const auto& q = p.orientation;
  t.setRotation(btQuaternion(btScalar(q.x()), btScalar(q.y()), btScalar(q.z()), btScalar(q.w())));
  return t;
}
}  // namespace

World::World(const Catalog& catalog, const SimSettings& settings)
    : catalog_(catalog), settings_(settings), bt_(std::make_unique<BulletParts>()) {
  auto& w = bt_->world;
  w.setGravity(btVector3(0, 0, btScalar(-settings.gravity)));
  w.getSolverInfo().m_numIterations = settings.solver_iterations;

  // the table top is the plane z = 0
  bt_->table_shape = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0);
  btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, bt_->table_shape.get());
  info.m_friction = 0.8f;
  bt_->table = std::make_unique<btRigidBody>(info);
  w.addRigidBody(bt_->table.get());
}

World::~World() = default;

int World::add(const TypeSpec& type, const Pose& footprint, BodyKind kind) {
  BulletParts::Body b;
  b.shape = make_body_shape(type);
  b.fixture = type.is_fixture() || kind == BodyKind::scenery;
  const btScalar mass = b.fixture ? btScalar(0) : btScalar(type.mass);
  btVector3 inertia(0, 0, 0);
  if (!b.fixture) b.shape.compound->calculateLocalInertia(mass, inertia);
  b.motion = std::make_unique<btDefaultMotionState>(to_bullet(footprint, b.shape.centre_height));
  btRigidBody::btRigidBodyConstructionInfo info(mass, b.motion.get(), b.shape.compound.get(), inertia);
  info.m_friction = btScalar(type.friction);
  info.m_rollingFriction = btScalar(settings_.rolling_friction);
  info.m_spinningFriction = btScalar(settings_.rolling_friction);
  info.m_restitution = 0.0f;
  info.m_linearDamping = btScalar(settings_.linear_damping);
  info.m_angularDamping = btScalar(settings_.angular_damping);
  b.body = std::make_unique<btRigidBody>(info);
  b.body->setActivationState(DISABLE_DEACTIVATION);  // sleeping depends on history; keep every body awake
  if (kind == BodyKind::scenery)
    b.body->setCollisionFlags(b.body->getCollisionFlags() | btCollisionObject::CF_NO_CONTACT_RESPONSE);
  bt_->world.addRigidBody(b.body.get());
  bt_->bodies.push_back(std::move(b));
  return static_cast<int>(bt_->bodies.size()) - 1;
}

void World::add_scene(const Scene& scene) {
  PLGA_CHECK(bt_->bodies.empty(), "add_scene needs an empty world");
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    add(catalog_.type(scene.objects[i].type), resting_pose(catalog_, scene, i));
}

void World::step(int n) {
  const btScalar dt = btScalar(settings_.timestep);
  for (int i = 0; i < n; ++i) {
    bt_->world.stepSimulation(dt, 0, dt);
    ++steps_;
  }
}

int World::body_count() const { return static_cast<int>(bt_->bodies.size()); }

Pose World::pose(int body) const {
  const auto& b = bt_->bodies.at(body);
  const btTransform& t = b.body->getWorldTransform();
  const btVector3 down = t.getBasis() * btVector3(0, 0, btScalar(-b.shape.centre_height));
  const btVector3 o = t.getOrigin() + down;
  const btQuaternion q = t.getRotation();
  Pose p;
  p.position = {o.x(), o.y(), o.z()};
  p.orientation = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z());
  return p;
}

Eigen::Vector3d World::linear_velocity(int body) const {
  const btVector3 v = bt_->bodies.at(body).body->getLinearVelocity();
  return {v.x(), v.y(), v.z()};
}

bool World::is_fixture(int body) const { return bt_->bodies.at(body).fixture; }

double World::bottom_height(int body) const {
  btVector3 lo, hi;
  bt_->bodies.at(body).body->getAabb(lo, hi);
  return lo.z();
}

btDiscreteDynamicsWorld& World::bullet() { return bt_->world; }
btRigidBody* World::rigid_body(int body) const { return bt_->bodies.at(body).body.get(); }

int World::index_of(const btRigidBody* body) const {
  if (body == bt_->table.get()) return -1;
  for (std::size_t i = 0; i < bt_->bodies.size(); ++i)
    if (bt_->bodies[i].body.get() == body) return static_cast<int>(i);
  return -2;
}

std::vector<int> World::contacts_of(const btRigidBody* body) const {
  std::vector<int> out;
  auto& dispatcher = bt_->dispatcher;
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
    const auto* a = static_cast<const btRigidBody*>(manifold->getBody0());
    const auto* b = static_cast<const btRigidBody*>(manifold->getBody1());
    if (a != body && b != body) continue;
    bool touching = false;
    for (int c = 0; c < manifold->getNumContacts(); ++c)
      if (manifold->getContactPoint(c).getDistance() < 0.001f) touching = true;
    if (touching) out.push_back(index_of(a == body ? b : a));
  }
  return out;
}

std::vector<int> World::contacts_of(int body) const { return contacts_of(rigid_body(body)); }

namespace {
struct AnyContact : btCollisionWorld::ContactResultCallback {
  explicit AnyContact(double distance) : within(btScalar(distance)) {}
  btScalar within;
  bool found = false;
  btScalar addSingleResult(btManifoldPoint& point, const btCollisionObjectWrapper*, int, int,
                           const btCollisionObjectWrapper*, int, int) override {
    if (point.getDistance() < within) found = true;
    return 0;
  }
};
}  // namespace

bool World::touching(btCollisionObject* probe, int body, double within) const {
  AnyContact result(within);
  bt_->world.contactPairTest(probe, rigid_body(body), result);
  return result.found;
}

bool World::touching(int a, int b, double within) const {
  AnyContact result(within);
  bt_->world.contactPairTest(a < 0 ? bt_->table.get() : rigid_body(a), b < 0 ? bt_->table.get() : rigid_body(b),
                             result);
  return result.found;
}

double World::surface_below(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, int ignore) const {
  double top = 0.0;
  for (int i = 0; i < body_count(); ++i) {
    if (i == ignore) continue;
    btVector3 a, b;
    bt_->bodies[i].body->getAabb(a, b);
    if (a.x() <= hi.x() && b.x() >= lo.x() && a.y() <= hi.y() && b.y() >= lo.y()) top = std::max(top, double(b.z()));
  }
  return top;
}

std::pair<Eigen::Vector2d, Eigen::Vector2d> World::footprint_box(int body) const {
  btVector3 a, b;
  bt_->bodies.at(body).body->getAabb(a, b);
  return {{a.x(), a.y()}, {b.x(), b.y()}};
}

bool World::at_rest(double speed) const {
  for (const auto& b : bt_->bodies)
    if (!b.fixture && b.body->getLinearVelocity().length() > speed) return false;
  return true;
}

std::uint64_t World::state_hash() const {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const auto& b : bt_->bodies) {
    const btTransform& t = b.body->getWorldTransform();
    const btQuaternion q = t.getRotation();
    const btScalar values[7] = {t.getOrigin().x(), t.getOrigin().y(), t.getOrigin().z(), q.x(), q.y(), q.z(), q.w()};
    h = fnv1a64(std::string_view(reinterpret_cast<const char*>(values), sizeof(values)), h);
  }
  return h;
}

}  // namespace plga::sim
