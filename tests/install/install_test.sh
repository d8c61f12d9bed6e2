#!/usr/bin/env bash
# Installs the client component into a temporary prefix, builds examples/detect_objects.cc against
# it twice (find_package(Sherlock) and pkg-config), then runs both builds: without a daemon they
# must report "unreachable" (exit 3); with a sherlockd on the built-in scene they must find the
# yellow cup (exit 0, an answer that says yellow).
# usage: install_test.sh <build dir> <source dir> <sherlockd> <DDS domain>
set -euo pipefail
build=$1 source=$2 sherlockd=$3 domain=$4
work=$(mktemp -d /tmp/sherlock-install-test-XXXXXX)
daemon=
cleanup() {
  if [[ -n $daemon ]]; then kill -INT "$daemon" 2>/dev/null || true; wait "$daemon" || true; fi
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

prefix=$work/prefix
cmake --install "$build" --component client --prefix "$prefix" >"$work/install.log" ||
  { cat "$work/install.log"; fail "cmake --install"; }
lib=$(find "$prefix" -name 'libsherlock_client.so' | head -1)
[[ -n $lib ]] || fail "no libsherlock_client.so under $prefix"
[[ -f $prefix/include/sherlock/client.h ]] || fail "no include/sherlock/client.h"
pc=$(find "$prefix" -name sherlock.pc | head -1)
[[ -n $pc ]] || fail "no sherlock.pc under $prefix"
[[ -n $(find "$prefix" -name SherlockConfig.cmake) ]] || fail "no SherlockConfig.cmake"
# The public headers are standard C++ only, and the library exports none of its internals.
if grep -rlE '#include [<"](dds/|pcl/|opencv2/|Eigen/|client/dds|engine/)' "$prefix/include"; then
  fail "a public header includes a non-standard header"
fi
if nm -DC --defined-only "$lib" | grep -vE ' sherlock::client::|^ *w |^ *U | std::| __gnu_cxx::' | grep -E 'sherlock' | head -3 | grep .; then
  fail "libsherlock_client.so exports internal symbols"
fi

# 1. CMake package.
cmake -S "$source/examples" -B "$work/cmake-build" -DCMAKE_PREFIX_PATH="$prefix" \
  >"$work/configure.log" 2>&1 || { cat "$work/configure.log"; fail "configure the example"; }
cmake --build "$work/cmake-build" >"$work/build.log" 2>&1 ||
  { cat "$work/build.log"; fail "build the example with find_package(Sherlock)"; }
# 2. pkg-config.
flags=$(PKG_CONFIG_PATH=$(dirname "$pc") pkg-config --cflags --libs sherlock)
libdir=$(PKG_CONFIG_PATH=$(dirname "$pc") pkg-config --variable=libdir sherlock)
c++ -std=c++20 "$source/examples/detect_objects.cc" $flags -Wl,-rpath,"$libdir" \
  -o "$work/detect_objects_pc" || fail "build the example with pkg-config ($flags)"

export SHERLOCK_DDS_DOMAIN=$domain
for exe in "$work/cmake-build/detect_objects" "$work/detect_objects_pc"; do
  set +e; out=$("$exe" 2>&1); rc=$?; set -e
  [[ $rc == 3 && $out == *unreachable* ]] || fail "$exe without a daemon: exit $rc, '$out'"
  echo "without a daemon: $out"
done

echo "source: {type: scene, scene: breakfast, cached_frames: 2}" >"$work/sherlockd.yaml"
"$sherlockd" --config "$work/sherlockd.yaml" --domain "$domain" >"$work/daemon.log" 2>&1 &
daemon=$!
for exe in "$work/cmake-build/detect_objects" "$work/detect_objects_pc"; do
  # The belief state confirms an object after a few frames: ask again until it has.
  for _ in $(seq 1 30); do
    set +e; out=$("$exe" 2>&1); rc=$?; set -e
    [[ $rc == 0 ]] && break
    kill -0 "$daemon" 2>/dev/null || { cat "$work/daemon.log"; fail "sherlockd exited"; }
    sleep 0.5
  done
  [[ $rc == 0 && $out == *yellow* ]] || fail "$exe with a daemon: exit $rc, '$out'"
  echo "with a daemon: $out"
done
echo PASS
