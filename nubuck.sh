#!/usr/bin/env bash
# Nubuck's one entry point: installs what is missing, builds, then runs or tests.
#
#   ./nubuck.sh run     build, start the viewer with the built-in operators and the demo
#                       (no display: render the demo headless to PNG files)
#   ./nubuck.sh test    build, run the whole test suite headless, then again under
#                       AddressSanitizer + UBSan (exit 0 = all passed in both);
#                       NUBUCK_TEST_SANITIZERS=0 skips the sanitizer pass
#   ./nubuck.sh asan    only the sanitizer pass (preset asan)
#   ./nubuck.sh bench   build, run the benchmark program and print its table
#   ./nubuck.sh docs    render the API reference and the guide into build/docs/html
#                       (any Doxygen warning, e.g. an undocumented function, fails it)
#   ./nubuck.sh package build the Debian packages nubuck and nubuck-dev into
#                       build/ci/package/ (then lintian on them, where installed)
#   ./nubuck.sh deps    only install the Debian packages
#
# Every step is incremental: packages already installed are not reinstalled, and the
# build only rebuilds what changed.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"
top=$(pwd)

packages=(
  cmake g++ ninja-build pkg-config fonts-dejavu-core
  qt6-base-dev libqt6opengl6-dev qt6-svg-dev libcgal-dev libgmp-dev libmpfr-dev libboost-dev
  libzmq3-dev cppzmq-dev libprotobuf-dev protobuf-compiler libglm-dev
  xvfb xauth libgl1-mesa-dri libglx-mesa0 libegl-mesa0 libegl1 libgles2 mesa-utils libegl-dev
  libgtest-dev libgmock-dev libbenchmark-dev libepoxy-dev clang-14 libfuzzer-14-dev
  qt6-websockets-dev qt6-httpserver-dev libjs-three chromium
  doxygen graphviz dpkg-dev
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev
)

say() { printf '\033[1mnubuck:\033[0m %s\n' "$*" >&2; }

ensure_packages() {
  local missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  say "installing Debian packages: ${missing[*]}"
  local sudo=()
  [ "$(id -u)" -eq 0 ] || sudo=(sudo)
  "${sudo[@]}" apt-get update -q
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
}

# build <preset>: configure once, then let Ninja rebuild only what changed.
build() {
  local preset=$1
  if [ ! -f "build/$preset/build.ninja" ]; then
    say "configuring ($preset)"
    cmake --preset "$preset" >/dev/null
  fi
  say "building ($preset)"
  cmake --build --preset "$preset"
}

# with_display <cmd...>: runs the command with one private Xvfb for the whole run, so
# GUI tests share a display instead of racing for one (see ARCHITECTURE.md, "Tests
# without a display").
with_display() {
  local fifo dir xvfb_pid display status=0
  dir=$(mktemp -d)
  fifo="$dir/displayfd"
  mkfifo "$fifo"
  Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp -noreset 3>"$fifo" 2>"$dir/xvfb.log" &
  xvfb_pid=$!
  read -r display <"$fifo"
  rm -f "$fifo"
  say "Xvfb on :$display"
  DISPLAY=":$display" "$@" || status=$?
  kill "$xvfb_pid" 2>/dev/null || true
  wait "$xvfb_pid" 2>/dev/null || true
  rm -rf "$dir"
  return $status
}

run_tests() {
  local preset=$1; shift
  with_display ctest --preset "$preset" "$@"
}

# The suite again, built with AddressSanitizer + UBSan (preset asan). Left out: the
# benchmark (not built there), the package test (a project built against the installed
# library does not link the sanitizer runtime) and the bounded fuzzer run (the fuzz
# build is sanitized already, and the first pass ran it).
run_sanitized_tests() {
  run_tests asan --label-exclude 'bench|package' --exclude-regex '^fuzz_frame_bounded$' "$@"
}

cmd=${1:-help}
shift || true
case "$cmd" in
  deps)
    ensure_packages ;;
  test)
    ensure_packages
    build ci
    build fuzz   # only the libFuzzer target, which the robustness tests run
    run_tests ci "$@"
    if [ "${NUBUCK_TEST_SANITIZERS:-1}" != 0 ]; then
      build asan
      run_sanitized_tests "$@"
    fi ;;
  asan)
    ensure_packages
    build asan
    run_sanitized_tests "$@" ;;
  bench)
    ensure_packages
    build ci
    with_display "build/ci/bin/nubuck-bench" "$@" ;;
  docs)
    ensure_packages
    [ -f build/ci/build.ninja ] || { say "configuring (ci)"; cmake --preset ci >/dev/null; }
    cmake --build build/ci --target docs
    say "API reference and guide: $top/build/docs/html/index.html" ;;
  package)
    ensure_packages
    build ci
    rm -rf build/ci/package
    (cd build/ci && cpack -G DEB -B "$top/build/ci/package" >/dev/null)
    rm -rf build/ci/package/_CPack_Packages
    for deb in build/ci/package/*.deb; do say "wrote $deb"; done
    if command -v lintian >/dev/null; then
      say "lintian:"
      lintian --tag-display-limit 0 build/ci/package/*.deb || true
    fi ;;
  run)
    ensure_packages
    build ci
    exec "$top/samples/run_demo.sh" "$top/build/ci/bin" "$@" ;;
  help|-h|--help)
    sed -n '2,18p' "$0" | sed 's/^# \{0,1\}//' ;;
  *)
    say "unknown command '$cmd' (try: run, test, asan, bench, docs, package, deps)"
    exit 2 ;;
esac
