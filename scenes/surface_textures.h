#pragma once
// Tileable textures for the floors, walls and ceilings of generated houses (style
// "realistic"), drawn procedurally: no licences to track, the same bytes on every machine.
// They are light and nearly grey, so the material colour they are multiplied with (MuJoCo
// modulates textures by the material's rgba) still tells the rooms apart.

#include <string>
#include <vector>

#include "core/canvas.h"

namespace mjnav::scenes {

enum class Surface { kWood, kTiles, kPlaster, kOutside };

struct SurfaceTexture {
  Surface surface = Surface::kPlaster;
  std::string name;      ///< MJCF texture name and file stem: "wood" -> textures/wood.png
  double metres = 1.0;  ///< the image covers metres x metres of surface
};

/// Every surface texture a house may use, in a fixed order.
const std::vector<SurfaceTexture>& SurfaceTextures();
const SurfaceTexture& SurfaceTextureOf(Surface surface);

/// The image, 128 x 128 pixels, seamless when tiled.
Canvas DrawSurfaceTexture(Surface surface);

}  // namespace mjnav::scenes
