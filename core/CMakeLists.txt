add_library(granary_core
  src/config_error.cpp
  src/config_reader.cpp
  src/pose.cpp
  src/motion.cpp
  src/file_name.cpp
  src/cloud_file.cpp
  src/pcd_header_check.cpp
  src/ply_header_check.cpp
  src/ply_body_check.cpp
  src/png_image.cpp
  src/yaml_text.cpp
  src/atomic_file.cpp
  src/number_text.cpp
  src/progress.cpp
  src/so3.cpp
  src/extrinsics.cpp)
target_include_directories(granary_core PUBLIC include)
target_include_directories(granary_core SYSTEM PUBLIC ${PCL_INCLUDE_DIRS})
find_package(PNG REQUIRED)
target_link_libraries(granary_core PUBLIC Eigen3::Eigen yaml-cpp ${PCL_COMMON_LIBRARIES} ${PCL_IO_LIBRARIES} PRIVATE PNG::PNG)
granary_target_options(granary_core)
# Deskewing is part of the simulator's bit-identity checks (deskew of a simulated scan); keep its
# rounding the one the simulator is built with.
target_compile_options(granary_core PRIVATE -ffp-contract=off)
