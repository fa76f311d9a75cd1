#include "granary/studies/store_merge.hpp"

#include <filesystem>

#include "granary/core/atomic_file.hpp"
#include "granary/core/config_error.hpp"
#include "granary/studies/results_store.hpp"
#include "granary/studies/store_lock.hpp"

namespace granary::studies {
namespace {

namespace fs = std::filesystem;

// Every store of one merge must come from one sweep; the first store seen sets which.
class SameSweep {
 public:
  std::size_t check(const std::string& store) {
    const ResultsStore s(store, StoreAccess::kReadOnly);
    const std::string fingerprint = s.meta("fingerprint");
    if (fingerprint.empty()) {
      throw core::ConfigError(store, 0, "meta.fingerprint",
                              "expected the fingerprint of the sweep that made the store, found none");
    }
    s.trials_total();  // a store whose meta does not parse would pass its fault to the merged one
    s.swept_fields();
    const std::string made_by = "'" + s.meta("name") + "' from " + s.meta("spec");
    if (first_.empty()) {
      first_ = store;
      fingerprint_ = fingerprint;
      made_by_ = made_by;
    } else if (fingerprint != fingerprint_) {
      throw core::ConfigError(store, 0, "",
                              "holds another sweep than " + first_ + " (sweep " + made_by + ", not " + made_by_ +
                                  "; their fingerprints differ): merge only the shards of one sweep");
    }
    return s.trial_count();
  }

 private:
  std::string first_, fingerprint_, made_by_;
};

}  // namespace

MergeSummary merge_stores(const std::vector<std::string>& input_dirs, const std::string& out_dir) {
  const std::string out_store = (fs::path(out_dir) / "results.sqlite").string();
  std::vector<std::string> inputs;
  for (const auto& d : input_dirs) inputs.push_back((fs::path(d) / "results.sqlite").string());
  SameSweep same;
  for (const auto& store : inputs) same.check(store);  // before --out is touched at all
  core::require_writable_directory(out_dir, "--out");
  fs::create_directories(out_dir);
  const StoreLock lock(out_dir);
  const bool had = fs::exists(out_store);
  const std::size_t existing = had ? same.check(out_store) : 0;

  MergeSummary summary;
  core::write_file_atomically(out_store, [&](const std::string& temp) {
    try {
      ResultsStore merged(temp, StoreAccess::kReadWrite);
      if (had) merged.merge_from(out_store);  // its trials first: they keep their rows
      for (const auto& store : inputs) merged.merge_from(store);
      summary.total = merged.trial_count();
      merged.settle();
    } catch (...) {
      for (const char* suffix : {"-wal", "-shm", "-journal"}) fs::remove(temp + suffix);
      throw;
    }
  });
  summary.added = summary.total - existing;
  return summary;
}

}  // namespace granary::studies
