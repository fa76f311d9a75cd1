// libgomp's entry for `#pragma omp parallel`, taken over for teams of one thread.
//
// Why: FLANN, under PCL's kd-tree, opens `#pragma omp parallel num_threads(1)` around every
// single query, and PCL's NDT queries it for every source point of every iteration. libgomp
// builds and joins a team even for one thread, with futex system calls each time; on a 2-core
// virtual machine that overhead was most of NDT's time and of a default run's
// (docs/benchmarks.md#openmp-teams-of-one). A team of one thread runs the region's body once on
// the calling thread, which is what this does without the team: OpenMP's orphaned constructs
// inside (loops, barriers, critical sections) act as in a team of one, so results are the same
// bit for bit. One difference: omp_get_level() inside reads 0, not 1; FLANN does not ask it.
// Every other team goes to libgomp.
//
// The definition takes effect because the executables export it (granary_registration's link
// options) and the dynamic linker then binds PCL's calls to it before libgomp's.
#include <dlfcn.h>

#include <cstdio>
#include <cstdlib>

namespace {

using ParallelFn = void (*)(void (*)(void*), void*, unsigned, unsigned);

ParallelFn libgomp_parallel() {
  static const ParallelFn real = [] {
    void* symbol = dlsym(RTLD_NEXT, "GOMP_parallel");
    if (symbol == nullptr) {
      std::fprintf(stderr, "granary: internal error: libgomp's GOMP_parallel not found\n");
      std::abort();
    }
    return reinterpret_cast<ParallelFn>(symbol);
  }();
  return real;
}

}  // namespace

extern "C" void GOMP_parallel(void (*fn)(void*), void* data, unsigned num_threads, unsigned flags) {
  if (num_threads == 1) {
    fn(data);
    return;
  }
  libgomp_parallel()(fn, data, num_threads, flags);
}
