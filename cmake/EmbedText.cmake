# Compiles a text file into a library, so the binary works from any directory: TEMPLATE (a
# .cpp.in holding @VARIABLE@) is configured to OUTPUT with VARIABLE set to FILE's contents, and
# CMake configures again whenever FILE changes.
function(granary_embed_text template output variable file)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
  file(READ ${file} ${variable})
  configure_file(${template} ${output} @ONLY)
endfunction()
