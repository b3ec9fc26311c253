#!/usr/bin/env bash
# The library as another project uses it (docs/api.md): install this build
# into a temporary prefix, build examples/embed against the installed
# package alone (find_package(intgrl)), run it from the project root, and
# check the max tracking error it prints against the thesis's Fig. 4.24
# value, 0.02417 rad (K1 = 30, G1 = 500: max |THCOM - TH| on the PRINT grid).
# Usage: embed_example.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1
root=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
test -x "$work/prefix/bin/intgrl"
test -f "$work/prefix/include/intgrl/intgrl.h"
test -f "$work/prefix/lib/cmake/intgrl/intgrlConfig.cmake"
test -f "$work/prefix/lib/intgrl/intgrl_plot.so"
if [ -f "$build/intgrl_jit.so" ]; then test -f "$work/prefix/lib/intgrl/intgrl_jit.so"; fi
cmake -S "$root/examples/embed" -B "$work/embed" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$work/prefix" > "$work/configure.log"
cmake --build "$work/embed" -j2 > "$work/build.log"
cd "$root"
out=$("$work/embed/embed_gimbal")
echo "$out"
case "$out" in
  *"max |THCOM - TH| = 0.02417 rad"*) ;;
  *) echo "expected max |THCOM - TH| = 0.02417 rad (thesis Fig. 4.24)" >&2; exit 1 ;;
esac
