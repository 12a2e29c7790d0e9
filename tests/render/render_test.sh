#!/bin/sh
# Renders a small run that breaks (a beam lattice pulled apart) and checks the image:
#   render_test.sh vtk      scripts/render-run (VTK offscreen under xvfb-run)
#   render_test.sh paraview docs/paraview/fracdem_view.py with pvpython
#   render_test.sh state    docs/paraview/fracdem.pvsm loaded into pvpython with the run's folder
#                           as the data directory (File > Load State > "Search files under
#                           specified directory"), on the run and on tests/render/sample_run.py's
#                           run with every part (breaks, walls)
# The ParaView modes exit 77 (skipped) when there is no ParaView with Python: pvpython from
# FRACDEM_PVPYTHON, else pvpython or pvbatch on PATH (Debian 12: python3-paraview, which
# conflicts with python3-vtk9; docs/paraview.md says how to have both).
# Environment: FRACDEM_BIN (the runner), FRACDEM_SOURCE (the source tree).
set -eu
mode="$1"
src="$FRACDEM_SOURCE"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
cat > "$tmp/scene.yaml" <<'YAML'
fracdem: 1
seed: 3
model: {type: square_lattice, nx: 30, ny: 8, spacing: 1.0, density: 1.0}
bonds: [{type: timoshenko_beam, E: 100.0, width: 0.3}]
fracture: [{type: strain_rotation, eps_max: {weibull: {scale: 0.02, shape: 4}}, theta_max: 0.1}]
loading:
  - {type: velocity, group: {x_below: 0.5}, v: [0, 0], dofs: xyt}
  - {type: velocity, group: {x_above: 28.5}, v: [0.5, 0], dofs: xyt}
damping: {type: viscous, gamma: 1.0}
integrator: {type: velocity_verlet, dt: 0.005}
output: [{type: vtk, every: 100}]
stop: {max_steps: 600}
YAML
"$FRACDEM_BIN" run "$tmp/scene.yaml" --out "$tmp/run" --quiet
pvpython_found() {
  pv="${FRACDEM_PVPYTHON:-}"
  if [ -n "$pv" ]; then
    [ -x "$pv" ] || { echo "render_test: FRACDEM_PVPYTHON=$pv is not an executable" >&2; exit 1; }
    return 0
  fi
  for p in pvpython pvbatch; do
    if command -v "$p" >/dev/null 2>&1; then pv="$(command -v "$p")"; return 0; fi
  done
  echo "render_test: neither pvpython nor pvbatch found (and FRACDEM_PVPYTHON not set): ParaView with Python is not installed (Debian 12: python3-paraview, see docs/paraview.md); skipped"
  exit 77
}
# pvpython without a display: under xvfb-run, from a display number of this process (xvfb-run -a
# alone starts at :99, where two tests starting together can meet) and with -ac (without it
# Xvfb refuses some connections of ParaView's renderer now and then); tried up to three times
# when ParaView still reports "bad X server connection".
run_pv() {
  if [ -n "${DISPLAY:-}" ]; then "$@"; return; fi
  for try in 1 2 3; do
    if xvfb-run -a -n $(( 200 + ($$ * 7 + try * 13) % 700 )) -s "-ac -screen 0 1920x1080x24" "$@" > "$tmp/pv.out" 2>&1; then
      cat "$tmp/pv.out"; return 0
    fi
    grep -q "bad X server connection" "$tmp/pv.out" || { cat "$tmp/pv.out"; return 1; }
    echo "render_test: ParaView found no X server (try $try of 3)"
  done
  cat "$tmp/pv.out"; return 1
}
case "$mode" in
  vtk)
    "$src/scripts/render-run" "$tmp/run" --out "$tmp/render.png" --width 800
    /usr/bin/python3 "$src/tests/render/check_png.py" "$tmp/render.png" 800 0 --crack
    ;;
  paraview)
    pvpython_found
    run_pv "$pv" "$src/docs/paraview/fracdem_view.py" "$tmp/run" --png "$tmp/pv.png" --size 900 300
    /usr/bin/python3 "$src/tests/render/check_png.py" "$tmp/pv.png" 900 300
    /usr/bin/python3 "$src/tests/render/sample_run.py" "$tmp/sample" > /dev/null
    run_pv "$pv" "$src/docs/paraview/fracdem_view.py" "$tmp/sample" --png "$tmp/pv_sample.png" --size 900 400
    /usr/bin/python3 "$src/tests/render/check_png.py" "$tmp/pv_sample.png" 900 400
    ;;
  state)
    pvpython_found
    /usr/bin/python3 "$src/tests/render/sample_run.py" "$tmp/sample" > /dev/null
    for run in run sample; do
      run_pv "$pv" "$src/tests/render/load_state.py" "$src/docs/paraview/fracdem.pvsm" "$tmp/$run" "$tmp/state_$run.png" 900 400 \
        > "$tmp/state_$run.log" 2>&1 || { cat "$tmp/state_$run.log"; exit 1; }
      grep "^load_state" "$tmp/state_$run.log"
      grep -q "the reader opens $tmp/$run/scene.pvd" "$tmp/state_$run.log" ||
        { echo "render_test: the state file did not open $tmp/$run/scene.pvd"; exit 1; }
      /usr/bin/python3 "$src/tests/render/check_png.py" "$tmp/state_$run.png" 900 400
    done
    ;;
  *) echo "render_test.sh: mode vtk, paraview or state" >&2; exit 2 ;;
esac
