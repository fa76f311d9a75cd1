add_library(granary_studies
  src/sweep_spec.cpp
  src/sweep_runner.cpp
  src/results_store.cpp
  src/sweep_summary.cpp
  src/axis_bias.cpp
  src/rig_summary.cpp
  src/photo_summary.cpp
  src/photo_trials.cpp
  src/regression_check.cpp
  src/slurm_job.cpp
  src/store_lock.cpp
  src/store_merge.cpp)
target_include_directories(granary_studies PUBLIC include)
target_link_libraries(granary_studies PUBLIC granary_experiment granary_photo granary_core
  nlohmann_json::nlohmann_json SQLite::SQLite3 TBB::tbb)
granary_target_options(granary_studies)
# A store's fingerprint names the granary that wrote it: another version may compute other numbers.
target_compile_definitions(granary_studies PRIVATE GRANARY_VERSION="${PROJECT_VERSION}")
