#!/usr/bin/env bash
# scripts/check-sizes must fail on a file over 400 lines and a function over 80 lines that say
# nothing of why, and pass on them once a comment says why: a tree made here, in a temp dir.
set -euo pipefail
check="$1"
root="$(mktemp -d)"
trap 'rm -rf "$root"' EXIT
mkdir -p "$root/core/src"
function_of() {  # function_of NAME LINES: a function NAME whose body is LINES lines long
  echo "int $1(int x) {"
  for ((i = 0; i < $2; ++i)); do echo "  x += $i;"; done
  echo "  return x;"
  echo "}"
}
{ function_of small 10; echo; function_of long_one 90; } > "$root/core/src/a.cpp"
if out="$("$check" --root "$root" 2>&1)"; then echo "FAIL: a 93-line function passed"; exit 1; fi
grep -q "core/src/a.cpp:15: function long_one is 93 lines" <<<"$out" || { echo "FAIL: expected long_one named in: $out"; exit 1; }
grep -q "function small" <<<"$out" && { echo "FAIL: a 13-line function was named: $out"; exit 1; }
{ function_of small 10; echo; echo "// Over 80 lines because it is one table."; function_of long_one 90; } > "$root/core/src/a.cpp"
"$check" --root "$root" >/dev/null || { echo "FAIL: a long function with its reason was rejected"; exit 1; }

for ((k = 0; k < 30; ++k)); do function_of "f$k" 12; done > "$root/core/src/big.cpp"
if out="$("$check" --root "$root" 2>&1)"; then echo "FAIL: a 450-line file passed"; exit 1; fi
grep -q "core/src/big.cpp: 450 lines" <<<"$out" || { echo "FAIL: expected big.cpp named in: $out"; exit 1; }
{ echo "// Over 400 lines because it is generated."; cat "$root/core/src/big.cpp"; } > "$root/core/src/big2.cpp"
mv "$root/core/src/big2.cpp" "$root/core/src/big.cpp"
"$check" --root "$root" >/dev/null || { echo "FAIL: a long file with its reason was rejected"; exit 1; }
echo "check-sizes catches long files and functions and accepts them with a reason"
