find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per layer, linking that layer's library alone (and so the layers below it);
# ctest sees every test case (gtest_discover_tests).
function(granary_test_binary name layer)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ${layer} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    GRANARY_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    GRANARY_BINARY="$<TARGET_FILE:granary>")
  granary_target_options(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

granary_test_binary(core_tests granary_core
  core/pose_test.cpp
  core/config_reader_test.cpp
  core/file_name_test.cpp
  core/png_image_test.cpp
  core/cloud_file_test.cpp
  core/yaml_text_test.cpp
  core/cloud_file_check_test.cpp
  core/atomic_file_test.cpp
  core/number_text_test.cpp
  core/progress_test.cpp
  core/so3_test.cpp
  core/extrinsics_test.cpp)
granary_test_binary(scenes_tests granary_scenes
  scenes/scene_test.cpp
  scenes/warehouse_test.cpp
  scenes/grain_surface_test.cpp
  scenes/silo_test.cpp
  scenes/mesh_labels_test.cpp
  scenes/mesh_reader_test.cpp
  scenes/mesh_repair_test.cpp
  scenes/mesh_writer_test.cpp
  scenes/scene_yaml_test.cpp)
granary_test_binary(sim_tests granary_sim
  sim/embree_scene_test.cpp
  sim/lidar_model_test.cpp
  sim/lidar_simulator_test.cpp
  sim/noise_free_planes_test.cpp
  sim/lidar_catalogue_test.cpp
  sim/lidar_physics_test.cpp
  sim/motion_test.cpp
  sim/random_test.cpp
  sim/rig_test.cpp
  sim/render_test.cpp)
granary_test_binary(photo_tests granary_photo
  photo/camera_test.cpp
  photo/collinearity_jacobian_test.cpp
  photo/network_test.cpp
  photo/fine_registration_test.cpp
  photo/photo_yaml_test.cpp
  photo/photo_pipeline_test.cpp
  photo/network_image_test.cpp
  photo/network_covariance_test.cpp
  photo/truth_model_test.cpp
  photo/rig_reference_test.cpp)
granary_test_binary(registration_tests granary_registration
  registration/method_test.cpp
  registration/convergence_test.cpp
  registration/native_engine_test.cpp
  registration/point_covariances_test.cpp
  registration/neighbour_grid_test.cpp
  registration/nearest_by_hint_test.cpp
  registration/native_model_test.cpp
  registration/pipeline_test.cpp
  registration/topology_test.cpp
  registration/openmp_single_thread_test.cpp)
granary_test_binary(metrics_tests granary_metrics
  metrics/pose_error_test.cpp
  metrics/point_to_plane_test.cpp
  metrics/accuracy_bound_test.cpp
  metrics/planar_consistency_test.cpp
  metrics/map_quality_test.cpp)
granary_test_binary(experiment_tests granary_experiment
  experiment/report_test.cpp
  experiment/experiment_yaml_test.cpp
  experiment/experiment_scene_test.cpp
  experiment/default_experiment_test.cpp
  experiment/preset_experiment_test.cpp
  experiment/method_ordering_test.cpp
  experiment/convergence_verdict_test.cpp
  experiment/motion_experiment_test.cpp
  experiment/overlap_test.cpp
  experiment/evaluation_set_test.cpp
  experiment/native_gicp_test.cpp
  experiment/native_drift_test.cpp
  experiment/native_cycle_test.cpp
  experiment/accuracy_bound_monte_carlo_test.cpp
  experiment/fixed_point_test.cpp
  experiment/rig_errors_test.cpp
  experiment/reference_rule_test.cpp
  experiment/run_progress_test.cpp)
granary_test_binary(studies_tests granary_studies
  studies/sweep_spec_test.cpp
  studies/sweep_runner_test.cpp
  studies/results_store_test.cpp
  studies/sweep_summary_test.cpp
  studies/axis_bias_test.cpp
  studies/rig_summary_test.cpp
  studies/regression_check_test.cpp
  studies/photo_sweep_test.cpp
  studies/slurm_job_test.cpp
  studies/store_merge_test.cpp)
granary_test_binary(apps_tests granary_studies
  apps/cli_test.cpp
  apps/cli_scene_test.cpp
  apps/register_cli_test.cpp
  apps/sweep_cli_test.cpp
  apps/duplicate_key_cli_test.cpp
  apps/sweep_slurm_cli_test.cpp
  apps/store_safety_cli_test.cpp
  apps/disk_full_cli_test.cpp
  apps/malformed_input_cli_test.cpp
  apps/summary_floor_cli_test.cpp
  apps/photo_cli_test.cpp
  apps/progress_cli_test.cpp)
add_dependencies(apps_tests granary)

# The layering (docs/conventions.md#layers): no #include or link reaches a layer above, and the
# check itself catches each kind of violation in a tree made for it.
add_test(NAME layering_holds COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-layers)
add_test(NAME layering_check_catches_violations
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_layers_test.sh ${PROJECT_SOURCE_DIR}/scripts/check-layers)
# Registration and the metrics run on real clouds: their test binaries, which link those layers
# alone, must not load Embree.
foreach(binary registration_tests metrics_tests)
  add_test(NAME ${binary}_load_no_embree
           COMMAND sh -c "ldd \"$<TARGET_FILE:${binary}>\" > \"$<TARGET_FILE:${binary}>.ldd\" && ! grep -i embree \"$<TARGET_FILE:${binary}>.ldd\"")
endforeach()
# PCL's OpenMP regions of one thread reach registration/src/openmp_single_thread.cpp only if the
# executable exports it.
add_test(NAME granary_exports_its_gomp_parallel
         COMMAND sh -c "nm -D --defined-only \"$<TARGET_FILE:granary>\" | grep -w GOMP_parallel")
# One concept a file and a function (docs/conventions.md#sizes-and-format).
add_test(NAME sizes_hold COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-sizes)
add_test(NAME sizes_check_catches_long_files_and_functions
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_sizes_test.sh ${PROJECT_SOURCE_DIR}/scripts/check-sizes)

# The readers of user input under libFuzzer (cmake/Sanitizers.cmake, docs/benchmarks.md#ci).
if(GRANARY_FUZZ)
  add_subdirectory(fuzz)
endif()
