add_library(mjnav_scenes
  catalog.cpp
  category.cpp
  floor_detection.cpp
  generate_scenes.cpp
  geom_names.cpp
  house_furnishing.cpp
  house_generator.cpp
  house_layout.cpp
  house_walls.cpp
  imported_objects.cpp
  java_properties.cpp
  mesh.cpp
  mesh_folder_catalog.cpp
  mesh_import.cpp
  mesh_scene_import.cpp
  mjcf_writer.cpp
  model_library.cpp
  mujoco_model.cpp
  nav_grid.cpp
  obstacle_field.cpp
  primitive_catalog.cpp
  realistic_structure.cpp
  ray_probe.cpp
  scene_folder.cpp
  scene_map.cpp
  scene_mesh_export.cpp
  scene_spec.cpp
  surface_textures.cpp
  texture_decode.cpp
  user_pattern.cpp
  sweethome_catalog.cpp
  zip_archive.cpp
)
add_library(mjnav::scenes ALIAS mjnav_scenes)
target_link_libraries(mjnav_scenes
  PUBLIC mjnav::core mujoco::mujoco
  PRIVATE assimp::assimp PkgConfig::LIBZIP PkgConfig::RE2 meshoptimizer::meshoptimizer)
