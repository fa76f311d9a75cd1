// Whether a run's directory holds a finished run: report.json with "complete": true (written
// last, by the final rename), and every file there parsing as what its name says it is.
#pragma once

#include <string>

namespace granary::experiment {

// "" when TARGET (a run's directory or its report.json) holds a complete run; else one line
// naming the file and what is wrong ("DIR/report.json: missing: the run did not complete").
std::string incomplete_run_problem(const std::string& target);

}  // namespace granary::experiment
