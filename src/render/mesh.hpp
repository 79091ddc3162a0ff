#pragma once
// Triangle meshes of catalog types, in the body frame (footprint origin), from the same parts Bullet uses.
#include <vector>

#include "config/catalog.hpp"

namespace plga::render {

struct Vertex {
  float position[3];
  float normal[3];
};

/// Flat-shaded triangles (three vertices each) of every part of `type`.
std::vector<Vertex> mesh_of(const TypeSpec& type);

}  // namespace plga::render
