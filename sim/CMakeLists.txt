# The LiDAR catalogue is sim/catalogue/lidars.yaml itself, compiled in.
granary_embed_text(src/lidar_catalogue_yaml.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/lidar_catalogue_yaml.cpp
                   GRANARY_LIDAR_CATALOGUE_YAML ${CMAKE_CURRENT_SOURCE_DIR}/catalogue/lidars.yaml)

add_library(granary_sim
  src/beam_generator.cpp
  src/beam_generator_risley.cpp
  src/beam_generator_spinning.cpp
  src/beam_generator_table.cpp
  src/block_schedule.cpp
  src/embree_scene.cpp
  src/general_echo_path.cpp
  src/lidar_catalogue.cpp
  src/lidar_model.cpp
  src/lidar_simulator.cpp
  src/packet_physics.cpp
  src/random.cpp
  src/render.cpp
  src/rig.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/lidar_catalogue_yaml.cpp)
target_include_directories(granary_sim PUBLIC include)
target_link_libraries(granary_sim PUBLIC granary_core granary_scenes embree TBB::tbb yaml-cpp)
granary_target_options(granary_sim)
# The casting loop's two packet paths must agree bit for bit: no fused multiply-add anywhere in
# the library (it would be a different rounding wherever the compiler may emit one).
target_compile_options(granary_sim PRIVATE -ffp-contract=off)
# The AVX-512 packet path, compiled for AVX-512 alone and chosen at run time (CPUs without it run
# the portable path).
include(CheckCXXCompilerFlag)
set(GRANARY_AVX512_FLAGS -mavx512f -mavx512dq -mavx512bw -mavx512vl)
check_cxx_compiler_flag("-mavx512f -mavx512dq -mavx512bw -mavx512vl" GRANARY_COMPILER_HAS_AVX512)
if(GRANARY_COMPILER_HAS_AVX512 AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  target_sources(granary_sim PRIVATE src/packet_physics_avx512.cpp)
  # GCC 12.2's avx512fintrin.h self-initialises its _mm512_undefined_* values, which -Wuninitialized flags
  # (-Wmaybe-uninitialized is GCC's alone: clang, in build-asan, would warn about the option).
  set(avx512_warnings -Wno-uninitialized)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    list(APPEND avx512_warnings -Wno-maybe-uninitialized)
  endif()
  set_source_files_properties(src/packet_physics_avx512.cpp PROPERTIES COMPILE_OPTIONS
                              "${GRANARY_AVX512_FLAGS};${avx512_warnings}")
  target_compile_definitions(granary_sim PRIVATE GRANARY_AVX512_PATH)
endif()
