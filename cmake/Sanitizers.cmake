# The sanitizer and fuzzing builds (docs/benchmarks.md#ci). Both are separate trees, never the
# release build whose numbers the studies compare: scripts/test builds build-asan when asked.
option(GRANARY_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GRANARY_FUZZ "Add the libFuzzer targets fuzz_* (needs clang; implies GRANARY_SANITIZE)" OFF)

if(GRANARY_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GRANARY_FUZZ=ON: libFuzzer needs clang (CXX=clang++ CC=clang), got ${CMAKE_CXX_COMPILER_ID}")
  endif()
  set(GRANARY_SANITIZE ON)
endif()

if(GRANARY_SANITIZE)
  # -O2 -g0: at -O1 clang leaves Eigen's and Ceres' expression templates (coeff(), Jet
  # arithmetic) as calls, each instrumented, and the suite outgrew the CI budget
  # (docs/benchmarks.md#ci has the times); -O2 inlines them and builds no slower. A finding still
  # names the functions (the symbol table). No NDEBUG: the asserts of granary, Eigen and PCL check too.
  set(CMAKE_CXX_FLAGS_RELEASE "-O2 -g0")
  set(CMAKE_C_FLAGS_RELEASE "-O2 -g0")
  # Every UB report is a failure, not a line in a log nobody reads.
  set(granary_sanitize_flags -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_compile_options(${granary_sanitize_flags})
  add_link_options(${granary_sanitize_flags})
  # Eigen stops trusting glibc's 16-byte malloc when it sees __SANITIZE_ADDRESS__ (GCC's ASan)
  # and over-aligns by hand, storing an offset before each block; Debian's PCL, built without
  # ASan, does not, so a block one side allocates and the other frees would be freed at the
  # wrong address. Both sides allocate as PCL does.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

# Coverage feedback for libFuzzer in the targets given: the readers the fuzzers drive and what
# they call, so libFuzzer sees past the fuzz target itself. Only there: the rest of the suite
# (ray casting, registration, the bundle adjustment) runs in this tree too, and every edge
# counter would slow it for no fuzzer's benefit.
function(granary_fuzz_coverage)
  if(GRANARY_FUZZ)
    foreach(target IN LISTS ARGN)
      target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
    endforeach()
  endif()
endfunction()

# Sources that only configure and call a PCL algorithm whose code is all template headers
# (registration/src/{icp,gicp,ndt,point_to_plane_icp}.cpp): compiled as Debian compiles PCL's
# libraries, uninstrumented. Instrumented, PCL's registration loops took most of the sanitizer
# suite's time, far beyond the CI budget (docs/benchmarks.md#ci). What they allocate is still
# ASan's memory, and granary's code on both sides of each call stays checked.
function(granary_uninstrumented_sources)
  if(GRANARY_SANITIZE)
    set_source_files_properties(${ARGN} DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} PROPERTIES
                                COMPILE_OPTIONS "-fno-sanitize=address,undefined")
  endif()
endfunction()
