#pragma once
// The grid flags shared by the commands that build navigation grids.

#include <CLI/CLI.hpp>

#include "cli/validators.h"

#include "core/nav_graph.h"

namespace mjnav::cli {

struct GridFlags {
  double cell = 0.5;
  int views = 4;
  double agent_radius = 0.2;
  double camera_height = 1.2;

  GridParams ToParams() const {
    GridParams p;
    p.cell = cell;
    p.views = views;
    p.agent_radius = agent_radius;
    p.camera_height = camera_height;
    p.agent_height = std::max(p.agent_height, camera_height + 0.1);
    return p;
  }
};

inline void AddGridFlags(CLI::App& cmd, GridFlags& flags) {
  cmd.add_option("--cell", flags.cell, "lattice pitch in metres, 0.25 to 0.5")
      ->check(FiniteRange(0.25, 0.5))
      ->capture_default_str();
  cmd.add_option("--views", flags.views, "headings per grid point K: 4, 6, 8 or 12 (rotations turn by 360/K)")
      ->check(CLI::IsMember({4, 6, 8, 12}))
      ->capture_default_str();
  cmd.add_option("--agent-radius", flags.agent_radius,
                 "agent radius in metres; a grid point is navigable when this cylinder touches nothing")
      ->check(FiniteRange(0.05, 1.0))
      ->capture_default_str();
  cmd.add_option("--camera-height", flags.camera_height, "camera height above the floor, metres")
      ->check(FiniteRange(0.2, 2.0))
      ->capture_default_str();
}

}  // namespace mjnav::cli
