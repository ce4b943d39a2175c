add_library(mjnav_dataset
  avd_export.cpp
  avd_import.cpp
  contact_sheet.cpp
  dataset.cpp
  dataset_folder.cpp
  h5_util.cpp
  image_io.cpp
  mat_file.cpp
  native_format.cpp
  node_views.cpp
  thor_format.cpp
  view_gather.cpp
  views.cpp
  visibility.cpp
)
add_library(mjnav::dataset ALIAS mjnav_dataset)
target_include_directories(mjnav_dataset PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(mjnav_dataset
  PUBLIC mjnav::core
  PRIVATE ${HDF5_CXX_LIBRARIES} ${HDF5_LIBRARIES} PkgConfig::MATIO PkgConfig::LIBPNG ${STB_LIBRARY})
