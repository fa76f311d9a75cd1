# The built-in default experiment is experiments/default.yaml itself, compiled in.
set(GRANARY_DEFAULT_EXPERIMENT ${PROJECT_SOURCE_DIR}/experiments/default.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${GRANARY_DEFAULT_EXPERIMENT})
file(READ ${GRANARY_DEFAULT_EXPERIMENT} GRANARY_DEFAULT_EXPERIMENT_YAML)
configure_file(src/default_experiment.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/default_experiment.cpp @ONLY)

add_library(granary_eval
  src/pose_error.cpp
  src/point_to_plane.cpp
  src/accuracy_bound.cpp
  src/planar_consistency.cpp
  src/map_quality.cpp
  src/cloud_evaluation.cpp
  src/cloud_report.cpp
  src/top_view.cpp
  src/report_markdown.cpp
  src/experiment_yaml.cpp
  src/pipeline_yaml.cpp
  src/scene_yaml.cpp
  src/experiment_runner.cpp
  src/extrinsics.cpp
  src/report.cpp
  src/cloud_registration.cpp
  src/results_store.cpp
  src/sweep_spec.cpp
  src/sweep_runner.cpp
  src/sweep_summary.cpp
  src/regression_check.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/default_experiment.cpp)
target_include_directories(granary_eval PUBLIC include PRIVATE src)
target_link_libraries(granary_eval PUBLIC granary_registration granary_sim granary_scenes
  yaml-cpp nlohmann_json::nlohmann_json SQLite::SQLite3 TBB::tbb)
granary_target_options(granary_eval)
