// A study small enough to run many times in a test: two 8-beam LiDARs, ICP alone, 10 iterations,
// about a second a trial, so that tests of stores and faults can run whole sweeps and runs.
#pragma once

#include <string>

#include "cli_fixture.hpp"

namespace granary::testing {

class QuickStudyTest : public CliTest {
 protected:
  // The sensor model, the experiment using it (quick.yaml), and spec.yaml: two seeds of it.
  void SetUp() override {
    CliTest::SetUp();
    write("small.yaml", "pattern: spinning\nelevations_deg: [-15, -10, -5, -2, 0, 2, 5, 10]\ncolumns: 720\n");
    write("quick.yaml",
          "sensors:\n"
          "  - {name: top, model: small.yaml, xyz_m: [0, 0, 1.9]}\n"
          "  - {name: front, model: small.yaml, xyz_m: [0.7, 0, 1.0], rpy_deg: [0, 5, 0]}\n"
          "pipeline: {methods: [icp], primary_method: icp, reference: top, crop: none,\n"
          "           registration: {max_iterations: 10}}\n");
    write_spec("spec.yaml", "quick", "2");
  }
  void write_spec(const std::string& file, const std::string& name, const std::string& seeds) const {
    write(file, "name: " + name + "\nexperiment: quick.yaml\nseeds: " + seeds + "\n");
  }
  Outcome sweep(const std::string& out, const std::string& extra = "", const std::string& spec = "spec.yaml") const {
    return granary("sweep " + path(spec) + " --out " + out + " --quiet " + extra);
  }
  // Baselines every quick run and sweep passes: the gate then fails only on what is unfinished.
  std::string run_baseline() const {
    write("run_baseline.json",
          R"({"checks": [{"sensor": "front", "method": "icp", "metric": "converged", "value": 0, "tolerance": 1}]})");
    return path("run_baseline.json");
  }
  std::string sweep_baseline() const {
    write("sweep_baseline.json", R"({"checks": [{"sensor": "front", "method": "icp", "metric": "success_rate",)"
                                 R"( "value": 0, "tolerance": 0, "higher_is_better": true}]})");
    return path("sweep_baseline.json");
  }
};

}  // namespace granary::testing
