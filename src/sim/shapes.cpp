#include "sim/shapes.hpp"

#include "core/error.hpp"

namespace plga::sim {

BodyShape make_body_shape(const TypeSpec& type) {
  BodyShape out;
  out.compound = std::make_unique<btCompoundShape>(true, static_cast<int>(type.parts.size()));
  out.centre_height = type.extent.z() / 2;
  for (const auto& part : type.parts) {
    std::unique_ptr<btCollisionShape> shape;
    const Eigen::Vector3d h = part.size / 2;
    switch (part.kind) {
      case PartSpec::Kind::box:
        shape = std::make_unique<btBoxShape>(btVector3(btScalar(h.x()), btScalar(h.y()), btScalar(h.z())));
        break;
      case PartSpec::Kind::cylinder:
        shape = std::make_unique<btCylinderShapeZ>(btVector3(btScalar(h.x()), btScalar(h.y()), btScalar(h.z())));
        break;
      case PartSpec::Kind::sphere: shape = std::make_unique<btSphereShape>(btScalar(h.x())); break;
      case PartSpec::Kind::prism: {
        auto hull = std::make_unique<btConvexHullShape>();
        for (const auto& p : part.polygon)
          for (double z : {-h.z(), h.z()})
            hull->addPoint(btVector3(btScalar(p.x()), btScalar(p.y()), btScalar(z)), false);
        hull->recalcLocalAabb();
        shape = std::move(hull);
        break;
      }
    }
    PLGA_CHECK(shape != nullptr, "unknown part kind");
    shape->setMargin(btScalar(0.001));
    btTransform local;
    local.setIdentity();
    local.setOrigin(
        btVector3(btScalar(part.offset.x()), btScalar(part.offset.y()), btScalar(part.offset.z() - out.centre_height)));
    local.setRotation(btQuaternion(btVector3(0, 0, 1), btScalar(part.yaw)));
    out.compound->addChildShape(local, shape.get());
    out.owned.push_back(std::move(shape));
  }
  return out;
}

}  // namespace plga::sim
