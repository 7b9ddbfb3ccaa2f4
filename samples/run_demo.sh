#!/usr/bin/env bash
# The main job of `./nubuck.sh run`: the viewer with the built-in operators and the
# Voronoi / Delaunay / hull demo. Without a display the viewer runs headless and the demo
# renders its views to PNG files instead.
#   run_demo.sh <bin dir> [demo options...]
set -euo pipefail
bin=$1
shift
say() { printf '\033[1mnubuck:\033[0m %s\n' "$*" >&2; }

runtime=$(mktemp -d)
endpoint="ipc://$runtime/viewer"
viewer_pid=
cleanup() {
  if [ -n "$viewer_pid" ] && kill -0 "$viewer_pid" 2>/dev/null; then
    kill "$viewer_pid" 2>/dev/null || true
    wait "$viewer_pid" 2>/dev/null || true
  fi
  rm -rf "$runtime"
}
trap cleanup EXIT

if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  say "starting the viewer; close its window to end the demo"
  "$bin/nubuck" --listen "$endpoint" &
  viewer_pid=$!
  NUBUCK_VIEWER="$endpoint" "$bin/vdh_demo" "$@"
  wait "$viewer_pid" || true
  viewer_pid=
else
  out="${NUBUCK_DEMO_OUTPUT:-$PWD/nubuck-demo}"
  mkdir -p "$out"
  say "no display: rendering the demo headless into $out"
  "$bin/nubuck" --headless --listen "$endpoint" >"$runtime/viewer.log" 2>&1 &
  viewer_pid=$!
  if ! NUBUCK_VIEWER="$endpoint" "$bin/vdh_demo" --screenshots "$out" "$@"; then
    say "the demo failed; the viewer's log follows"
    cat "$runtime/viewer.log" >&2
    exit 1
  fi
  say "done: the demo's views are in $out:"
  ls -1 "$out"/*.png "$out"/*.svg >&2
fi
