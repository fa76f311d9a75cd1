// granary merge: the union of the stores of one sweep's shards, all or nothing. Stores of
// different sweeps (their fingerprints differ) are refused before anything is written.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace granary::studies {

struct MergeSummary {
  std::size_t added = 0;  // trials new to OUT_DIR's store
  std::size_t total = 0;  // trials in it after the merge
};

// Validates every input store (read-only), then writes OUT_DIR/results.sqlite under a temporary
// name and renames it into place. A store already in OUT_DIR is kept and must match too.
MergeSummary merge_stores(const std::vector<std::string>& input_dirs, const std::string& out_dir);

}  // namespace granary::studies
