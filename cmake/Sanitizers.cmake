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
  # -O1 -g0 keep the cold build and the instrumented suite inside the CI budget; a finding still
  # names the functions (the symbol table), which is what a first look needs. No NDEBUG: the
  # asserts of granary, Eigen and PCL's headers check too.
  set(CMAKE_CXX_FLAGS_RELEASE "-O1 -g0")
  set(CMAKE_C_FLAGS_RELEASE "-O1 -g0")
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

if(GRANARY_FUZZ)
  # Coverage feedback in all of granary's code, so libFuzzer sees past the fuzz target itself.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
