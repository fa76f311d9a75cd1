add_library(granary_metrics
  src/pose_error.cpp
  src/point_to_plane.cpp
  src/accuracy_bound.cpp
  src/accuracy_bound_two_cloud.cpp
  src/planar_consistency.cpp
  src/map_quality.cpp
  src/cloud_evaluation.cpp)
target_include_directories(granary_metrics PUBLIC include)
target_link_libraries(granary_metrics PUBLIC granary_registration granary_core Eigen3::Eigen)
granary_target_options(granary_metrics)
