#!/bin/sh
# Writes docs/paraview/fracdem.pvsm, the ParaView state file of the view fracdem_view.py builds,
# from a small run that has every part (tests/render/sample_run.py): particles, bonds, breaks,
# walls, polygons left empty. The run's folder in the file is runs/transverse_ply, which
# File > Load State > "Search files under specified directory" replaces by any run folder.
# Needs pvpython (Debian 12: python3-paraview, see docs/paraview.md; PVPYTHON names another one)
# and, without a display, xvfb-run.
#   docs/paraview/make_state.sh [OUT.pvsm]
set -eu
here="$(cd "$(dirname "$0")" && pwd)"
src="$(cd "$here/../.." && pwd)"
out="${1:-$here/fracdem.pvsm}"
pv="${PVPYTHON:-pvpython}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/runs"
/usr/bin/python3 "$src/tests/render/sample_run.py" "$tmp/runs/transverse_ply" > /dev/null
run_pv() {
  if [ -n "${DISPLAY:-}" ]; then "$@"; else xvfb-run -a -s "-ac -screen 0 1920x1080x24" "$@"; fi
}
(cd "$tmp" && run_pv "$pv" "$here/fracdem_view.py" runs/transverse_ply --save-state "$tmp/state.pvsm" --size 1600 600)
# The run's folder as the relative runs/transverse_ply, whatever the temporary folder was.
sed "s|$tmp/||g" "$tmp/state.pvsm" > "$out"
if grep -q "$tmp" "$out"; then echo "make_state: $out still names $tmp" >&2; exit 1; fi
echo "make_state: wrote $out"
