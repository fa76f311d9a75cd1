// OpenMP regions of one thread run on the calling thread without a libgomp team; larger teams
// are libgomp's; and the definition is the one the dynamic linker gives PCL's libraries.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <set>
#include <string>
#include <thread>

extern "C" void GOMP_parallel(void (*fn)(void*), void* data, unsigned num_threads, unsigned flags);

namespace {

struct Calls {
  std::atomic<int> count{0};
  std::mutex mutex;
  std::set<std::thread::id> threads;
};

void body(void* data) {
  auto* calls = static_cast<Calls*>(data);
  ++calls->count;
  std::lock_guard<std::mutex> lock(calls->mutex);
  calls->threads.insert(std::this_thread::get_id());
}

TEST(OpenMpSingleThread, ATeamOfOneRunsTheBodyOnceOnTheCallingThread) {
  Calls calls;
  GOMP_parallel(body, &calls, 1, 0);
  EXPECT_EQ(calls.count.load(), 1);
  EXPECT_EQ(calls.threads, std::set<std::thread::id>{std::this_thread::get_id()});
}

TEST(OpenMpSingleThread, ALargerTeamIsLibgompsWithOneCallPerThread) {
  Calls calls;
  GOMP_parallel(body, &calls, 2, 0);
  EXPECT_EQ(calls.count.load(), 2);
  EXPECT_EQ(calls.threads.size(), 2u);
}

TEST(OpenMpSingleThread, TheDynamicLinkerBindsPclsCallsToGranarysDefinition) {
  void* bound = dlsym(RTLD_DEFAULT, "GOMP_parallel");
  ASSERT_NE(bound, nullptr);
  EXPECT_EQ(bound, reinterpret_cast<void*>(&GOMP_parallel));
  Dl_info info{};
  ASSERT_NE(dladdr(bound, &info), 0);
  EXPECT_EQ(std::string(info.dli_fname).find("libgomp"), std::string::npos) << info.dli_fname;
}

}  // namespace
