// Internal: the fixed-point test. Every method of every pair started exactly at the truth, on the
// same clouds: how far it walks away is the bias of its objective, whatever the initial error.
#pragma once

#include "granary/experiment/experiment_runner.hpp"

namespace granary::experiment::detail {

// Fills every row's `drift` (rows in star order, as run_experiment leaves them).
void run_fixed_point(ExperimentOutcome& out, const core::ProgressFn& progress = {});

}  // namespace granary::experiment::detail
