#!/bin/sh
# Installs this build of fracdem into a temporary prefix, checks that the installed
# public headers compile alone, builds the out-of-tree example plugin
# (docs/examples/softening_spring) against the installed package, and runs its
# scene with the installed runner: the plugin must load and the lattice break in
# two through it.
# Usage: out_of_tree.sh BUILD_DIR SOURCE_DIR
set -eu
build="$1"
src="$2"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
log() { echo "out_of_tree: $*"; }

cmake --install "$build" --prefix "$work/prefix" > "$work/install.log" || { cat "$work/install.log"; exit 1; }
log "installed into a temporary prefix"

# Every public header, and nothing else, in one translation unit.
for h in "$work/prefix/include/fracdem/"*.hpp; do echo "#include \"fracdem/$(basename "$h")\""; done > "$work/all_headers.cpp"
${CXX:-c++} -std=c++20 -fsyntax-only -fopenmp -I "$work/prefix/include" "$work/all_headers.cpp"
if grep -rq '"\(simulation\|scene\|plugin_catalog\|broad_phase\)\.hpp"' "$work/prefix/include"; then
  log "an installed header includes a private kernel header"; exit 1
fi
log "the installed headers compile alone"

cmake -S "$src/docs/examples/softening_spring" -B "$work/example" -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DCMAKE_BUILD_TYPE=Release > "$work/configure.log" || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/example" > "$work/build.log" || { cat "$work/build.log"; exit 1; }
log "built the example plugin against the installed package"

FRACDEM_PLUGIN_PATH="$work/example" OMP_NUM_THREADS=1 "$work/prefix/bin/fracdem" plugins | grep -q softening_spring
FRACDEM_PLUGIN_PATH="$work/example" OMP_NUM_THREADS=1 "$work/prefix/bin/fracdem" run \
  "$src/docs/examples/softening_spring/scene.yaml" --quiet --out "$work/run"
grep -q '"stop_reason": "broken in two"' "$work/run/run.json" || { cat "$work/run/run.json"; exit 1; }
grep -q ',softening_spring,' "$work/run/breaks.csv"
log "the installed runner ran the scene with the plugin; the lattice broke in two"

# A program on the public driver API (docs/examples/session_driver), built
# against the installed package: it loads a scene, steps it, reads a column and
# an observable, writes a checkpoint and continues a fresh session from it bit
# for bit (its exit status says so).
cmake -S "$src/docs/examples/session_driver" -B "$work/driver" -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DCMAKE_BUILD_TYPE=Release > "$work/driver-configure.log" || { cat "$work/driver-configure.log"; exit 1; }
cmake --build "$work/driver" > "$work/driver-build.log" || { cat "$work/driver-build.log"; exit 1; }
OMP_NUM_THREADS=1 "$work/driver/session_driver" "$src/tests/scenes/small_tension.yaml" 1500 "$work/driver.fdc"
log "a program on the installed public API stepped, checkpointed and continued bit-identically"
