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
  core/cloud_file_test.cpp)
granary_test_binary(scenes_tests granary_scenes
  scenes/scene_test.cpp
  scenes/warehouse_test.cpp
  scenes/grain_surface_test.cpp
  scenes/silo_test.cpp
  scenes/mesh_labels_test.cpp
  scenes/mesh_reader_test.cpp
  scenes/mesh_repair_test.cpp
  scenes/mesh_writer_test.cpp)
granary_test_binary(sim_tests granary_sim
  sim/embree_scene_test.cpp
  sim/lidar_model_test.cpp
  sim/lidar_simulator_test.cpp
  sim/lidar_catalogue_test.cpp
  sim/lidar_physics_test.cpp
  sim/motion_test.cpp
  sim/random_test.cpp
  sim/rig_test.cpp
  sim/render_test.cpp)
granary_test_binary(registration_tests granary_registration
  registration/method_test.cpp
  registration/pipeline_test.cpp
  registration/topology_test.cpp)
granary_test_binary(eval_tests granary_eval
  eval/pose_error_test.cpp
  eval/point_to_plane_test.cpp
  eval/accuracy_bound_test.cpp
  eval/planar_consistency_test.cpp
  eval/map_quality_test.cpp
  eval/report_test.cpp
  eval/experiment_yaml_test.cpp
  eval/extrinsics_test.cpp
  eval/default_experiment_test.cpp
  eval/scene_yaml_test.cpp
  eval/preset_experiment_test.cpp
  eval/method_ordering_test.cpp
  eval/motion_experiment_test.cpp
  eval/overlap_test.cpp)
granary_test_binary(apps_tests granary_eval
  apps/cli_test.cpp
  apps/cli_scene_test.cpp
  apps/register_cli_test.cpp
  apps/sweep_cli_test.cpp)
add_dependencies(apps_tests granary)
