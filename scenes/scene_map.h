#pragma once
// The top-down picture of a scene: floors, walls and furniture as the agent's height band
// cuts them, furniture coloured by category with labels, navigable nodes, the exit.

#include <mujoco/mujoco.h>

#include "core/canvas.h"
#include "core/nav_graph.h"
#include "scenes/scene_spec.h"

namespace mjnav::scenes {

/// Colour of a category on maps (and later on segmentation pictures).
Rgb CategoryColor(const std::string& category);

/// Draws the map at `pixels_per_metre`.
Canvas DrawSceneMap(const SceneSpec& spec, const NavGraph& graph, const mjModel* model,
                    double pixels_per_metre = 48.0);

}  // namespace mjnav::scenes
