#pragma once
// Procedural texture images. One image is one tile of an object's surface (0.10 m x 0.10 m), so every
// pattern wraps seamlessly at its edges and keeps its features coarse enough to read at ~26 px.
#include <opencv2/core.hpp>

#include "config/catalog.hpp"

namespace plga {

/// A size x size image (CV_8UC3, channel order R, G, B) showing a texture: seamlessly tileable,
/// deterministic (same spec -> same bytes on every run), drawn from spec.pattern with spec.color/color2.
/// color2 is the grain (wooden), mottle (granite), grout (tiles), mortar (brick), weave (carpet) or
/// stripes (tiger); rainbow ignores both colours; the other patterns shade spec.color only.
/// Throws UserError for an unknown pattern.
cv::Mat make_texture_image(const TextureSpec& spec, int size);

}  // namespace plga
