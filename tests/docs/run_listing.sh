#!/usr/bin/env bash
# Builds one listing of the guide and, with --run, runs it against a headless viewer.
#   run_listing.sh <build dir> <target> [--run <viewer binary>]
set -euo pipefail
build_dir=$1
target=$2
echo "== build $target (-Wall -Wextra -Werror)"
cmake --build "$build_dir" --target "$target"
[ "${3:-}" = --run ] || exit 0
viewer=$4
work=$(mktemp -d)
viewer_pid=
cleanup() {
  if [ -n "$viewer_pid" ]; then
    kill "$viewer_pid" 2>/dev/null || true
    wait "$viewer_pid" 2>/dev/null || true
  fi
  rm -rf "$work"
}
trap cleanup EXIT
endpoint="ipc://$work/viewer"
"$viewer" --headless --no-operators --listen "$endpoint" >"$work/viewer.log" 2>&1 &
viewer_pid=$!
echo "== run $target against a headless viewer"
cd "$work"
if ! NUBUCK_VIEWER="$endpoint" timeout 120 "$build_dir/bin/$target"; then
  echo "$target failed; the viewer's log:"
  cat "$work/viewer.log"
  exit 1
fi
echo "$target passed"
