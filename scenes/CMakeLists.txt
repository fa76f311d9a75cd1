# The preset catalogue (scenes/presets/*.yaml) is compiled in, so the binary works from any cwd.
file(GLOB GRANARY_PRESET_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/presets/*.yaml)
set(GRANARY_PRESET_TABLE "")
foreach(preset_file ${GRANARY_PRESET_FILES})
  get_filename_component(preset_name ${preset_file} NAME_WE)
  file(READ ${preset_file} preset_text)
  string(APPEND GRANARY_PRESET_TABLE "      {\"${preset_name}\", R\"granary_yaml(${preset_text})granary_yaml\"},\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${preset_file})
endforeach()
configure_file(src/presets.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/presets.cpp @ONLY)

add_library(granary_scenes
  src/scene.cpp
  src/mesh_builder.cpp
  src/grain_surface.cpp
  src/warehouse.cpp
  src/warehouse_equipment.cpp
  src/warehouse_hall.cpp
  src/warehouse_structure.cpp
  src/silo.cpp
  src/mesh_file.cpp
  src/mesh_labels.cpp
  src/mesh_reader.cpp
  src/mesh_text_check.cpp
  src/off_header_check.cpp
  src/mesh_repair.cpp
  src/mesh_writer.cpp
  src/scene_spec.cpp
  src/scene_yaml.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/presets.cpp)
target_include_directories(granary_scenes PUBLIC include)
target_link_libraries(granary_scenes PUBLIC granary_core Eigen3::Eigen OpenMeshCore)
granary_target_options(granary_scenes)
