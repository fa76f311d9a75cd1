add_executable(granary
  main.cpp
  cmd_run.cpp
  cmd_register.cpp
  cmd_sweep.cpp
  sweep_slurm.cpp
  cmd_check.cpp
  cmd_simulate.cpp
  cmd_evaluate.cpp
  cmd_scene.cpp
  cmd_photo.cpp
  cloud_argument.cpp
  thread_option.cpp
  seed_option.cpp
)
target_link_libraries(granary PRIVATE granary_studies granary_photo CLI11::CLI11 TBB::tbb)
granary_target_options(granary)
# The executable sits at the top of build/, where the scripts and README expect it.
set_target_properties(granary PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
