# Warnings and flags set once for every granary target.
option(GRANARY_WERROR "Treat warnings in granary's own code as errors (CI turns it on)" OFF)

function(granary_target_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wno-deprecated-declarations)
  if(GRANARY_WERROR)
    # Third-party headers come in as system headers (PCL's explicitly, the rest as imported
    # targets), so their own warnings are silent. GCC 12 still reports these two from code of
    # Eigen, PCL and libstdc++ inlined into ours (false positives in those headers): they stay
    # warnings.
    target_compile_options(${target} PRIVATE -Werror)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      target_compile_options(${target} PRIVATE -Wno-error=array-bounds -Wno-error=maybe-uninitialized)
    endif()
  endif()
endfunction()
