# libFuzzer targets (GRANARY_FUZZ=ON, cmake/Sanitizers.cmake), one per reader of user input;
# scripts/fuzz runs them. Each starts from its seed corpus in corpus/<name>/; an input a fuzzer
# found crashing goes to regressions/<name>/ and is replayed by ctest from then on.
function(granary_fuzz_target name library)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ${library})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  granary_fuzz_coverage(${name})
  granary_target_options(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  # Given files, not directories, a fuzz target runs each once and fuzzes nothing.
  file(GLOB inputs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}/*
       ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}/*)
  add_test(NAME ${name}_replays_corpus COMMAND ${name} ${inputs})
endfunction()

granary_fuzz_target(fuzz_experiment granary_experiment fuzz_experiment.cpp)
granary_fuzz_target(fuzz_sweep granary_studies fuzz_sweep.cpp)
granary_fuzz_target(fuzz_extrinsics granary_scenes fuzz_extrinsics.cpp)
foreach(format pcd ply)
  granary_fuzz_target(fuzz_cloud_${format} granary_scenes fuzz_cloud.cpp)
  target_compile_definitions(fuzz_cloud_${format} PRIVATE GRANARY_FUZZ_EXTENSION=".${format}")
endforeach()
foreach(format ply obj stl off)
  granary_fuzz_target(fuzz_mesh_${format} granary_scenes fuzz_mesh.cpp)
  target_compile_definitions(fuzz_mesh_${format} PRIVATE GRANARY_FUZZ_EXTENSION=".${format}")
endforeach()
