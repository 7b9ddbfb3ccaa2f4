#!/usr/bin/env bash
# Accepts rendered images as the new golden images, after you have looked at them.
#
#   tests/render/accept_goldens.sh [build-dir] [name...]
#
# The render tests write every image they compare to <build-dir>/render-output/<name>.png
# (default build dir: build/ci, else build/dev). Without names, every image there whose
# content differs from its golden (or that has none) is copied to tests/render/golden/.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
top=$(cd "$here/../.." && pwd)
build=${1:-}
if [ -z "$build" ]; then
  for candidate in "$top/build/ci" "$top/build/dev"; do
    if [ -d "$candidate/render-output" ]; then build=$candidate; break; fi
  done
else
  shift
fi
out="$build/render-output"
if [ -z "$build" ] || [ ! -d "$out" ]; then
  echo "accept_goldens: no render-output folder; run 'ctest -L render' first" >&2
  exit 1
fi
names=("$@")
if [ ${#names[@]} -eq 0 ]; then
  for f in "$out"/*.png; do
    [ -e "$f" ] || continue
    names+=("$(basename "$f" .png)")
  done
fi
accepted=0
for name in "${names[@]}"; do
  src="$out/$name.png"
  dst="$here/golden/$name.png"
  if [ ! -f "$src" ]; then
    echo "accept_goldens: $src does not exist" >&2
    exit 1
  fi
  if [ -f "$dst" ] && cmp -s "$src" "$dst"; then
    continue
  fi
  cp "$src" "$dst"
  echo "accepted $name"
  accepted=$((accepted + 1))
done
echo "accept_goldens: $accepted image(s) accepted into tests/render/golden/"
