#!/usr/bin/env bash
# Builds the Debian packages with CPack, unpacks them with dpkg-deb -x into a temporary
# root (no installation), checks what they hold and declare, then builds samples/hello_mesh
# against the unpacked nubuck-dev with find_package(Nubuck) and runs it against the
# unpacked viewer.
#   deb_test.sh <build dir> <source dir> <version>
set -euo pipefail
build_dir=$1
source_dir=$2
version=$3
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
fail() { echo "FAIL: $*"; exit 1; }

echo "== cpack -G DEB"
(cd "$build_dir" && cpack -G DEB -B "$work/packages" >"$work/cpack.log" 2>&1) ||
  { cat "$work/cpack.log"; fail "cpack failed"; }
runtime="$work/packages/nubuck_${version}_amd64.deb"
dev="$work/packages/nubuck-dev_${version}_amd64.deb"
for deb in "$runtime" "$dev"; do
  [ -f "$deb" ] || { ls "$work/packages"; fail "no $(basename "$deb")"; }
  [ "$(dpkg-deb -f "$deb" Version)" = "$version" ] || fail "$(basename "$deb") is not version $version"
done

echo "== what the packages declare"
depends=$(dpkg-deb -f "$runtime" Depends)
echo "nubuck Depends: $depends"
for lib in libqt6core6 libzmq5 libc6 libegl1 libjs-three; do
  [[ "$depends" == *"$lib"* ]] || fail "nubuck does not depend on $lib"
done
dev_depends=$(dpkg-deb -f "$dev" Depends)
for lib in libprotobuf-dev libzmq3-dev cppzmq-dev libgmp-dev; do
  [[ "$dev_depends" == *"$lib"* ]] || fail "nubuck-dev does not depend on $lib"
done

echo "== dpkg-deb -x into $work/root"
root="$work/root"
dpkg-deb -x "$runtime" "$root"
dpkg-deb -x "$dev" "$root"
for f in usr/bin/nubuck usr/bin/nubuck-operators usr/bin/nubuck-relay usr/bin/nubuck-replay \
         usr/share/doc/nubuck/copyright usr/share/doc/nubuck-dev/copyright; do
  [ -e "$root/$f" ] || fail "missing from the packages: /$f"
done
# Every public header of the source tree is in nubuck-dev.
(cd "$source_dir/libnbclient/include" && find nb -name '*.h') | sort >"$work/headers.expected"
(cd "$root/usr/include" && find nb -name '*.h') | sort >"$work/headers.packaged"
diff -u "$work/headers.expected" "$work/headers.packaged" ||
  fail "nubuck-dev's headers differ from libnbclient/include (- missing, + extra)"
config=$(find "$root/usr" -name NubuckConfig.cmake | head -n 1)
[ -n "$config" ] || fail "nubuck-dev has no NubuckConfig.cmake"
[ "$("$root/usr/bin/nubuck" --version)" = "nubuck $version (protocol nubuck.v1)" ] ||
  fail "nubuck --version says '$("$root/usr/bin/nubuck" --version)', not $version"

echo "== hello_mesh against the unpacked nubuck-dev, with find_package(Nubuck)"
cmake -S "$source_dir/samples/hello_mesh" -B "$work/hello" -G Ninja \
  -DCMAKE_PREFIX_PATH="$root/usr" -DCMAKE_BUILD_TYPE=Release >"$work/configure.log" 2>&1 ||
  { cat "$work/configure.log"; fail "hello_mesh does not configure"; }
grep -q "$root/usr" "$work/hello/CMakeCache.txt" || fail "find_package did not use the unpacked root"
cmake --build "$work/hello" >"$work/build.log" 2>&1 || { cat "$work/build.log"; fail "hello_mesh does not build"; }

echo "== hello_mesh against the unpacked viewer"
endpoint="ipc://$work/viewer"
"$root/usr/bin/nubuck" --headless --no-operators --listen "$endpoint" >"$work/viewer.log" 2>&1 &
viewer_pid=$!
NUBUCK_VIEWER="$endpoint" timeout 60 "$work/hello/hello_mesh" | tee "$work/hello.out" ||
  { cat "$work/viewer.log"; fail "hello_mesh failed"; }
grep -q "sent a tetrahedron" "$work/hello.out" || fail "hello_mesh did not send its mesh"
echo "deb test passed"
