#!/usr/bin/env bash
# scripts/check-layers must fail on an upward include, an upward link and a test binary linking
# another layer, and pass on a tree that keeps the layering: a tree made here, in a temp dir.
set -euo pipefail
check="$1"
root="$(mktemp -d)"
trap 'rm -rf "$root"' EXIT
mkdir -p "$root/registration/src" "$root/sim/src" "$root/tests/metrics"
echo '#include "granary/core/pose.hpp"' > "$root/registration/src/ok.cpp"
echo '#include "granary/scenes/scene.hpp"' > "$root/sim/src/ok.cpp"
echo 'target_link_libraries(granary_registration PUBLIC granary_core)' > "$root/registration/CMakeLists.txt"
"$check" --root "$root" >/dev/null || { echo "FAIL: a tree that keeps the layering was rejected"; exit 1; }

expect_violation() {  # expect_violation WHAT PATTERN
  if out="$("$check" --root "$root" 2>&1)"; then echo "FAIL: $1 passed"; exit 1; fi
  grep -q -- "$2" <<<"$out" || { echo "FAIL: $1: expected '$2' in: $out"; exit 1; }
}
echo '#include "granary/sim/embree_scene.hpp"' > "$root/registration/src/up.cpp"
expect_violation "registration including sim" "registration/src/up.cpp:1: layer registration includes granary/sim/"
rm "$root/registration/src/up.cpp"
echo '  #  include "granary/experiment/report.hpp"' > "$root/tests/metrics/up_test.cpp"
expect_violation "a metrics test including experiment" "tests/metrics/up_test.cpp:1: layer metrics includes granary/experiment/"
rm "$root/tests/metrics/up_test.cpp"
echo 'target_link_libraries(granary_registration PUBLIC granary_sim granary_core)' > "$root/registration/CMakeLists.txt"
expect_violation "registration linking sim" "registration/CMakeLists.txt:1: layer registration links granary_sim"
echo 'target_link_libraries(granary_registration PUBLIC granary_core)' > "$root/registration/CMakeLists.txt"
printf 'granary_test_binary(metrics_tests granary_experiment\n  metrics/x_test.cpp)\n' > "$root/tests/CMakeLists.txt"
expect_violation "metrics_tests linking experiment" "metrics_tests links granary_experiment (expected granary_metrics"
echo "check-layers catches every violation it was shown"
