add_library(granary_experiment
  src/experiment_yaml.cpp
  src/pipeline_yaml.cpp
  src/experiment_runner.cpp
  src/evaluation_set.cpp
  src/fixed_point.cpp
  src/cloud_registration.cpp
  src/cloud_registration_report.cpp
  src/cloud_report.cpp
  src/top_view.cpp
  src/report.cpp
  src/report_markdown.cpp
  src/rig_errors.cpp
  src/run_completeness.cpp)
# The built-in default experiment is experiments/default.yaml itself, compiled in.
granary_embed_text(src/default_experiment.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/default_experiment.cpp
                   GRANARY_DEFAULT_EXPERIMENT_YAML ${PROJECT_SOURCE_DIR}/experiments/default.yaml)
target_sources(granary_experiment PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/default_experiment.cpp)
target_include_directories(granary_experiment PUBLIC include PRIVATE src)
target_link_libraries(granary_experiment PUBLIC granary_metrics granary_registration granary_sim granary_scenes
  granary_core nlohmann_json::nlohmann_json TBB::tbb)
granary_target_options(granary_experiment)
