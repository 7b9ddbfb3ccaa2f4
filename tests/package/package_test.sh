#!/usr/bin/env bash
# Installs Nubuck into a temporary prefix, then builds samples/hello_mesh against it the
# way a user's project would: with find_package(Nubuck), and again with pkg-config; builds
# every C++ listing of README.md the same way with -Wall -Wextra -Wpedantic -Werror. The
# CMake-built sample then runs against the installed viewer.
#   package_test.sh <build dir> <source dir>
set -euo pipefail
build_dir=$1
source_dir=$2
work=$(mktemp -d)
viewer_pid=
cleanup() {
  [ -n "$viewer_pid" ] && kill "$viewer_pid" 2>/dev/null && wait "$viewer_pid" 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT
prefix="$work/prefix"

echo "== install into $prefix"
cmake --install "$build_dir" --prefix "$prefix" >"$work/install.log"
for f in bin/nubuck include/nb/nb.h include/nb/session.h; do
  [ -e "$prefix/$f" ] || { echo "missing after install: $f"; exit 1; }
done
config=$(find "$prefix" -name NubuckConfig.cmake | head -n 1)
[ -n "$config" ] || { echo "NubuckConfig.cmake not installed"; exit 1; }
pc=$(find "$prefix" -name nubuck-client.pc | head -n 1)
[ -n "$pc" ] || { echo "nubuck-client.pc not installed"; exit 1; }

echo "== find_package(Nubuck)"
cmake -S "$source_dir/samples/hello_mesh" -B "$work/hello" -G Ninja \
  -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release >"$work/configure.log" ||
  { cat "$work/configure.log"; exit 1; }
cmake --build "$work/hello" >"$work/build.log" || { cat "$work/build.log"; exit 1; }
[ -x "$work/hello/hello_mesh" ]

echo "== pkg-config nubuck-client"
export PKG_CONFIG_PATH
PKG_CONFIG_PATH=$(dirname "$pc")
flags=$(pkg-config --cflags --libs nubuck-client)
# shellcheck disable=SC2086
g++ -std=c++20 "$source_dir/samples/hello_mesh/main.cpp" -o "$work/hello_pc" $flags

echo "== README.md's C++ listings, warning-free, as an outside project"
# Every \`\`\`cpp block of the README becomes a program of one CMake project built
# against the installed package with -Wall -Wextra -Wpedantic -Werror, with the
# hello_mesh sample beside them.
readme="$work/readme"
bash "$source_dir/tests/package/extract_cpp_listings.sh" "$source_dir/README.md" "$readme"
cp "$source_dir/samples/hello_mesh/main.cpp" "$readme/hello_mesh.cpp"
cmake -S "$readme" -B "$readme/build" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_BUILD_TYPE=Release >"$work/readme-configure.log" ||
  { cat "$work/readme-configure.log"; exit 1; }
cmake --build "$readme/build" >"$work/readme-build.log" 2>&1 ||
  { cat "$work/readme-build.log"; exit 1; }

echo "== run the sample against the installed viewer"
endpoint="ipc://$work/viewer"
"$prefix/bin/nubuck" --headless --no-operators --listen "$endpoint" >"$work/viewer.log" 2>&1 &
viewer_pid=$!
NUBUCK_VIEWER="$endpoint" timeout 60 "$work/hello/hello_mesh" | tee "$work/hello.out"
grep -q "sent a tetrahedron" "$work/hello.out"
NUBUCK_VIEWER="$endpoint" timeout 60 "$work/hello_pc" >/dev/null
echo "package test passed"
