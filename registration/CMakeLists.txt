add_library(granary_registration
  src/cloud.cpp
  src/preprocess.cpp
  src/method.cpp
  src/convergence.cpp
  src/icp.cpp
  src/point_to_plane_icp.cpp
  src/ndt.cpp
  src/gicp.cpp
  src/se3.cpp
  src/kdtree.cpp
  src/neighbour_grid.cpp
  src/nearest_by_hint.cpp
  src/native_settings.cpp
  src/point_covariances.cpp
  src/native_engine.cpp
  src/native_model.cpp
  src/overlap.cpp
  src/topology.cpp
  src/pipeline.cpp
  src/openmp_single_thread.cpp)
target_include_directories(granary_registration PUBLIC include)
target_include_directories(granary_registration SYSTEM PUBLIC ${PCL_INCLUDE_DIRS})
target_link_libraries(granary_registration PUBLIC granary_core Eigen3::Eigen ${PCL_LIBRARIES}
                      TBB::tbb PRIVATE nanoflann::nanoflann)
granary_target_options(granary_registration)
# src/openmp_single_thread.cpp: pulled from the archive into every executable that links this
# library, and exported, so that PCL's OpenMP regions of one thread reach it.
target_link_options(granary_registration INTERFACE "LINKER:--undefined=GOMP_parallel"
                    "LINKER:--export-dynamic-symbol=GOMP_parallel")
target_link_libraries(granary_registration PRIVATE ${CMAKE_DL_LIBS})
granary_uninstrumented_sources(src/icp.cpp src/gicp.cpp src/ndt.cpp src/point_to_plane_icp.cpp)
