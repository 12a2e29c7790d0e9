#!/bin/sh
# Installs this build of fracdem into a temporary prefix, checks that the installed
# public headers compile alone, builds every example of docs/examples (a plugin of
# each family a plugin author writes, and a program on the public driver API)
# against the installed package in one CMake project, runs each example's scene
# with the installed runner, and runs the examples' tests, which use the installed
# test kit (fracdem::testing).
# Usage: out_of_tree.sh BUILD_DIR SOURCE_DIR
set -eu
build="$1"
src="$2"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
log() { echo "out_of_tree: $*"; }
started=$(date +%s)

cmake --install "$build" --prefix "$work/prefix" > "$work/install.log" || { cat "$work/install.log"; exit 1; }
log "installed into a temporary prefix"

# Every public header, and nothing else, in one translation unit (the test kit's
# fracdem/testing.hpp needs GoogleTest's headers, which the system has).
for h in "$work/prefix/include/fracdem/"*.hpp "$work/prefix/include/fracdem/testing/"*.hpp; do
  echo "#include \"${h#"$work/prefix/include/"}\""
done > "$work/all_headers.cpp"
${CXX:-c++} -std=c++20 -fsyntax-only -fopenmp -I "$work/prefix/include" "$work/all_headers.cpp"
if grep -rq '"\(simulation\|scene\|plugin_catalog\|broad_phase\)\.hpp"' "$work/prefix/include"; then
  log "an installed header includes a private kernel header"; exit 1
fi
test -f "$work/prefix/lib/cmake/fracdem/fracdemTestingTargets.cmake" || { log "the test kit is not in the package"; exit 1; }
log "the installed headers compile alone; the package has the test kit"

# Versioned sonames: libfracdem.so -> libfracdem.so.N -> libfracdem.so.VERSION, N the
# kernel's kAbiVersion; the runner and the plugins need libfracdem.so.N; plugins have none.
abi=$(sed -n 's/.*kAbiVersion = \([0-9]*\);.*/\1/p' "$src/framework/include/fracdem/version.hpp")
version=$(sed -n 's/^project(fracdem VERSION \([0-9.]*\).*/\1/p' "$src/CMakeLists.txt")
soname() { readelf -d "$1" | sed -n 's/.*(SONAME).*\[\(.*\)\]/\1/p'; }
for lib in fracdem fracdem_testing; do
  l="$work/prefix/lib/lib$lib.so"
  test "$(readlink "$l")" = "lib$lib.so.$abi" || { ls -l "$l"*; log "lib$lib.so is not a link to lib$lib.so.$abi"; exit 1; }
  test "$(readlink "$l.$abi")" = "lib$lib.so.$version" || { ls -l "$l"*; log "lib$lib.so.$abi is not a link to lib$lib.so.$version"; exit 1; }
  test -f "$l.$version" && test ! -L "$l.$version" || { log "lib$lib.so.$version is not a file"; exit 1; }
  test "$(soname "$l.$version")" = "lib$lib.so.$abi" || { readelf -d "$l.$version"; log "lib$lib: soname is not lib$lib.so.$abi"; exit 1; }
done
readelf -d "$work/prefix/bin/fracdem" | grep -q "(NEEDED).*\[libfracdem.so.$abi\]" ||
  { readelf -d "$work/prefix/bin/fracdem"; log "the runner does not need libfracdem.so.$abi"; exit 1; }
n=0
for p in "$work/prefix/lib/fracdem/plugins/"*.so; do
  test -z "$(soname "$p")" || { log "plugin $(basename "$p") has a soname"; exit 1; }
  # (the analysis plugins link no kernel: the runner's copy resolves their symbols)
  if readelf -d "$p" | grep "(NEEDED).*\[libfracdem\.so" | grep -qv "\[libfracdem.so.$abi\]"; then
    readelf -d "$p"; log "plugin $(basename "$p") needs a kernel other than libfracdem.so.$abi"; exit 1
  fi
  readelf -d "$p" | grep -q "(NEEDED).*\[libfracdem.so.$abi\]" && n=$((n + 1))
done
test "$n" -gt 0 || { log "no installed plugin needs libfracdem.so.$abi"; exit 1; }
log "sonames: libfracdem.so.$abi and libfracdem_testing.so.$abi (files .$version); the runner and $n plugins need libfracdem.so.$abi, no plugin has a soname"

# The example scenes and the ParaView views under share/fracdem; the installed runner checks
# every installed scene (from outside the source tree, with the installed plugins).
share="$work/prefix/share/fracdem"
for s in "$src/scenes/"*.yaml; do
  cmp -s "$s" "$share/scenes/$(basename "$s")" || { log "share/fracdem/scenes/$(basename "$s") is not installed"; exit 1; }
done
test "$(ls "$share/scenes" | wc -l)" -eq "$(ls "$src/scenes/"*.yaml | wc -l)" || { ls "$share/scenes"; log "share/fracdem/scenes has other files"; exit 1; }
for f in fracdem.pvsm fracdem_view.py; do
  cmp -s "$src/docs/paraview/$f" "$share/paraview/$f" || { log "share/fracdem/paraview/$f is not installed"; exit 1; }
done
for s in "$share/scenes/"*.yaml; do
  (cd "$work" && env -u FRACDEM_PLUGIN_PATH OMP_NUM_THREADS=1 "$work/prefix/bin/fracdem" check "$s" > "$work/check.log" 2>&1) ||
    { cat "$work/check.log"; log "fracdem check $(basename "$s") failed on the installed scene"; exit 1; }
done
log "share/fracdem: $(ls "$share/scenes" | wc -l) scenes (each passes the installed fracdem check), the ParaView state file and script"

# All examples in one build, warnings as errors: seven plugins (and the softening
# spring without its save/restore), their test programs, the session driver.
ex="$work/examples"
cmake -S "$src/docs/examples" -B "$ex" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release \
  "-DCMAKE_CXX_FLAGS=-Wall -Wextra" -DCMAKE_COMPILE_WARNING_AS_ERROR=ON > "$work/configure.log" 2>&1 ||
  { cat "$work/configure.log"; exit 1; }
cmake --build "$ex" --parallel 2 > "$work/build.log" 2>&1 || { cat "$work/build.log"; exit 1; }
log "built the examples against the installed package ($(( $(date +%s) - started )) s so far)"

FRACDEM_PLUGIN_PATH=""
for d in softening_spring linear_dashpot delayed_rupture symplectic_euler harmonic_shaking bond_damage energy_table; do
  FRACDEM_PLUGIN_PATH="$FRACDEM_PLUGIN_PATH${FRACDEM_PLUGIN_PATH:+:}$ex/$d"
done
export FRACDEM_PLUGIN_PATH OMP_NUM_THREADS=1
plugins=$("$work/prefix/bin/fracdem" plugins)
for p in bond/softening_spring contact/linear_dashpot fracture/delayed_rupture integrator/symplectic_euler \
         loading/harmonic_shaking analysis/bond_damage output/energy_table; do
  echo "$plugins" | grep -q "${p#*/}" || { echo "$plugins"; log "the runner does not list $p"; exit 1; }
done
log "the installed runner lists the seven example plugins"

# Each example's scene with the installed runner: run EXAMPLE STOP_REASON (its start)
run() {
  out="$work/run-$1"
  "$work/prefix/bin/fracdem" run "$src/docs/examples/$1/scene.yaml" --quiet --out "$out" > "$out.log" 2>&1 \
    || { cat "$out.log"; log "fracdem run $1/scene.yaml failed"; exit 1; }
  grep -q "\"stop_reason\": \"$2" "$out/run.json" || { cat "$out/run.json"; log "$1: expected stop '$2'"; exit 1; }
}
run softening_spring "broken in two"
grep -q ',softening_spring,' "$work/run-softening_spring/breaks.csv"
run linear_dashpot "max_time reached"
run delayed_rupture "broken in two"
grep -q ',central_spring,.*,creep$' "$work/run-delayed_rupture/breaks.csv"  # its own cause
run symplectic_euler "static equilibrium"
run harmonic_shaking "max_steps reached"
run bond_damage "broken in two"
head -1 "$work/run-bond_damage/observables.csv" | grep -q 'bond_damage,bond_max_strain'
run energy_table "max_steps reached"
test "$(wc -l < "$work/run-energy_table/energies.csv")" -eq 52
log "the installed runner ran every example's scene with its plugin ($(( $(date +%s) - started )) s so far)"

# The examples' tests, on the installed kit: physics against analytic results,
# one thread against two, restarts from checkpoints, reference cases.
# Waiting threads sleep instead of spinning: the two-thread checks split a few
# dozen particles, and on a machine busy with other work a spinning team waits
# for a descheduled partner at every barrier (19 s instead of 6 s here).
(cd "$ex" && OMP_WAIT_POLICY=PASSIVE ctest --output-on-failure --parallel 2 > "$work/ctest.log" 2>&1) ||
  { cat "$work/ctest.log"; exit 1; }
log "the examples' tests pass on the installed test kit: $(grep -o '[0-9]* tests passed\|100% tests passed.*' "$work/ctest.log" | head -1)"

# A program on the public driver API (docs/examples/session_driver): it loads a
# scene, steps it, reads a column and an observable, writes a checkpoint and
# continues a fresh session from it bit for bit (its exit status says so).
"$ex/session_driver/session_driver" "$src/tests/scenes/small_tension.yaml" 1500 "$work/driver.fdc"
log "a program on the installed public API stepped, checkpointed and continued bit-identically"
# The Python module, when this build has it: imported from the installed prefix
# (not the build tree), it runs a scene with the installed plugins.
if [ -d "$build/python/fracdem" ]; then
  site=$(ls -d "$work/prefix"/lib/python3*/dist-packages 2>/dev/null | head -1)
  test -n "$site" && test -f "$site/fracdem/__init__.py" || { log "the Python module is not installed"; exit 1; }
  (cd "$work" && env -u FRACDEM_PLUGIN_PATH PYTHONPATH="$site" /usr/bin/python3 - "$src/tests/scenes/small_tension.yaml" "$site" <<'PY'
import sys, fracdem
assert fracdem.__file__.startswith(sys.argv[2]), fracdem.__file__  # the installed one
s = fracdem.Session(fracdem.load(sys.argv[1], set={"stop.max_steps": 300}))
r = s.run(out="py-run")
assert r["status"] == "completed" and r["steps"] == 300, r
assert fracdem.read_run("py-run").observables["step"][-1] == 300
PY
  ) || { log "the installed Python module failed"; exit 1; }
  log "the installed Python module imports from the prefix and runs a scene"
fi
log "done in $(( $(date +%s) - started )) s"
