# The imagery network and its fine registration against a reference cloud (docs/photo.md).
add_library(granary_photo
  src/camera.cpp
  src/collinearity_jacobian.cpp
  src/network.cpp
  src/reference_cloud.cpp
  src/rig_reference.cpp
  src/triangulation.cpp
  src/coarse_start.cpp
  src/cloud_planes.cpp
  src/fine_registration.cpp
  src/network_covariance.cpp
  src/photo_experiment.cpp
  src/photo_report.cpp
  src/photo_yaml.cpp
  src/residual_image.cpp
  src/network_image.cpp)
target_include_directories(granary_photo PUBLIC include)
target_link_libraries(granary_photo PUBLIC granary_core granary_scenes granary_sim Eigen3::Eigen Ceres::ceres
                      PRIVATE nanoflann::nanoflann nlohmann_json::nlohmann_json yaml-cpp)
granary_target_options(granary_photo)
