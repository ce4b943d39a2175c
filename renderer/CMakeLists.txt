add_library(mjnav_renderer
  gl_context.cpp
  parallel_renderer.cpp
  render_lod.cpp
  render_scenes.cpp
  room_portals.cpp
  scene_dataset.cpp
  view_renderer.cpp
)
add_library(mjnav::renderer ALIAS mjnav_renderer)
target_link_libraries(mjnav_renderer
  PUBLIC mjnav::dataset mjnav::scenes mjnav::core mujoco::mujoco
  PRIVATE PkgConfig::OSMESA meshoptimizer::meshoptimizer)
