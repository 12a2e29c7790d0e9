#!/bin/sh
# Renders a small run that breaks (a beam lattice pulled apart) and checks the image:
#   render_test.sh vtk      scripts/render-run (VTK offscreen under xvfb-run)
#   render_test.sh paraview docs/paraview/fracdem_view.py with pvpython; exit 77 (skipped)
#                           when ParaView is not installed (FRACDEM_PARAVIEW=1 scripts/install-deps)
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
case "$mode" in
  vtk)
    "$src/scripts/render-run" "$tmp/run" --out "$tmp/render.png" --width 800
    /usr/bin/python3 "$src/tests/render/check_png.py" "$tmp/render.png" 800 0 --crack
    ;;
  paraview)
    if ! command -v pvpython >/dev/null 2>&1; then
      echo "render_test: pvpython not found: ParaView is not installed (FRACDEM_PARAVIEW=1 scripts/install-deps); skipped"
      exit 77
    fi
    run_pv() {
      if [ -n "${DISPLAY:-}" ]; then "$@"; else xvfb-run -a -s "-screen 0 1920x1080x24" "$@"; fi
    }
    run_pv pvpython "$src/docs/paraview/fracdem_view.py" "$tmp/run" --png "$tmp/pv.png" --size 900 300
    /usr/bin/python3 "$src/tests/render/check_png.py" "$tmp/pv.png" 900 300 --crack
    ;;
  *) echo "render_test.sh: mode vtk or paraview" >&2; exit 2 ;;
esac
