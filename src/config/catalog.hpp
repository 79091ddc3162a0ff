#pragma once
// The catalog of object types and textures (assets/catalog.yaml). A type is a rigid body built from
// primitive parts; a texture is an appearance. Sim builds Bullet shapes from the parts, render builds
// meshes from the same parts, so what is simulated is what is drawn.
#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace plga {

/// One primitive part of a body, in the body frame (origin at the centre of the footprint, z up,
/// bottom of the body at z = 0).
struct PartSpec {
  enum class Kind { box, cylinder, sphere, prism };
  Kind kind = Kind::box;
  Eigen::Vector3d size =
      Eigen::Vector3d::Zero();           ///< box: full extents; cylinder: (2r, 2r, h); sphere: (2r, 2r, 2r); m
  std::vector<Eigen::Vector2d> polygon;  ///< prism: convex outline in the part frame, m
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  ///< centre of the part in the body frame, m
  double yaw = 0.0;                                  ///< rotation of the part about z, rad
};

struct TypeSpec {
  std::string name;
  double mass = 0.1;      ///< kg; 0 makes a fixture that never moves (sink, stove, bins)
  double friction = 0.8;  ///< Coulomb coefficient, dimensionless
  std::vector<PartSpec> parts;
  Eigen::Vector3d extent = Eigen::Vector3d::Zero();  ///< axis-aligned size of all parts at yaw 0, m
  bool is_fixture() const { return mass == 0.0; }
};

struct TextureSpec {
  std::string name;
  std::string pattern = "solid";                     ///< solid, or a procedural pattern (wooden, granite, tiles, ...)
  Eigen::Vector3d color = Eigen::Vector3d::Zero();   ///< base colour, linear 0..1 RGB
  Eigen::Vector3d color2 = Eigen::Vector3d::Zero();  ///< second colour of a pattern
};

/// The procedural patterns render/textures.cpp knows how to draw.
const std::vector<std::string>& texture_patterns();

class Catalog {
 public:
  /// Strictly load a catalog file; UserError with file:line:col on any problem.
  static Catalog load(const std::filesystem::path& file);
  /// assets/catalog.yaml of the installed assets.
  static const Catalog& standard();

  const TypeSpec& type(const std::string& name) const;        ///< UserError naming allowed types if unknown
  const TextureSpec& texture(const std::string& name) const;  ///< UserError naming allowed textures if unknown
  bool has_type(const std::string& name) const { return type_index_.count(name) > 0; }
  bool has_texture(const std::string& name) const { return texture_index_.count(name) > 0; }
  int type_index(const std::string& name) const;
  int texture_index(const std::string& name) const;

  const std::vector<TypeSpec>& types() const { return types_; }
  const std::vector<TextureSpec>& textures() const { return textures_; }
  std::vector<std::string> type_names() const;
  std::vector<std::string> texture_names() const;
  std::filesystem::path file() const { return file_; }

 private:
  std::filesystem::path file_;
  std::vector<TypeSpec> types_;
  std::vector<TextureSpec> textures_;
  std::map<std::string, int> type_index_;
  std::map<std::string, int> texture_index_;
};

/// Footprint pose of scene object `i`: as sampled, or, for an object standing on another (ObjectSpec::on),
/// lifted to the highest top of its support's parts under the inner half of its footprint (a rack's bars,
/// a tray's floor, a towel). Physics and the camera both place stacked objects with it.
Pose resting_pose(const Catalog& catalog, const Scene& scene, std::size_t i);

}  // namespace plga
