#!/usr/bin/env bash
# Installs the build into a temporary prefix, moves the prefix, and runs the installed `sot`
# from another working directory: plugins, data and the dashboard must be found relative to the
# installed files, and no source or build path may be left in them.
#
# usage: install_test.sh CMAKE BUILD_DIR SOURCE_DIR BUILD_TREE_SOT
set -euo pipefail
cmake=$1 build=$2 source=$3 build_sot=$4
source=$(cd "$source" && pwd -P)
build=$(cd "$build" && pwd -P)
build_sot=$(cd "$(dirname "$build_sot")" && pwd -P)/$(basename "$build_sot")

work=$(mktemp -d "${TMPDIR:-/tmp}/sot-install-test.XXXXXX")
server=""
cleanup() {
  if [ -n "$server" ]; then kill "$server" 2>/dev/null || true; fi
  rm -rf "$work"
}
trap cleanup EXIT

fail() {
  echo "install_test: $*" >&2
  exit 1
}

"$cmake" --install "$build" --prefix "$work/staged" >"$work/install.log" ||
  fail "cmake --install failed: $(tail -5 "$work/install.log")"
mv "$work/staged" "$work/moved"
prefix=$work/moved
sot=$prefix/bin/sot
mkdir -p "$work/elsewhere"
cd "$work/elsewhere"
# Nothing from the environment may point at the build: what is found, is found by layout.
unset SOT_PLUGIN_PATH SOT_PROJECT_ROOT LD_LIBRARY_PATH

for f in bin/sot lib/libsot.so lib/sot/plugins/sot_tutorial.so lib/sot/plugins/sot_dynamics.so \
  share/sot/deploy/humanoid.json share/sot/robots/adult_humanoid/adult_humanoid.urdf \
  share/sot/schema/deployment.schema.json share/sot/dashboard/index.html \
  share/sot/dashboard/node_modules/three/build/three.module.js; do
  [ -e "$prefix/$f" ] || fail "not installed: $f"
done
[ ! -e "$prefix/share/sot/dashboard/node_modules/playwright-core" ] ||
  fail "a test-only package of the dashboard was installed"

# No absolute path of the source or build tree in any installed file. Debug information (in a
# Debug build) may name the sources: it is not used at run time, so it is left out of the check.
find "$prefix/bin" "$prefix/lib" -type f \( -name 'sot*' -o -name 'libsot*' \) -exec objcopy --strip-debug {} \; ||
  fail "objcopy --strip-debug failed"
for tree in "$source" "$build"; do
  if hits=$(grep -rlaF -- "$tree" "$prefix"); then
    fail "installed files name $tree:"$'\n'"$hits"
  fi
done

"$sot" check "$prefix/share/sot/deploy/humanoid.json" || fail "sot check humanoid.json failed"

"$sot" types >"$work/types.txt" || fail "sot types failed"
for type in InvertedPendulum FeedbackController Dynamic FeaturePoint6d Task SOT Device; do
  grep -q "^$type " "$work/types.txt" || fail "sot types does not list $type"
done

# The same bytes as the build tree's sot (whose own values cli_test checks).
print=robot.state,controller.force
run5() { "$1" run "$2" --ticks 5 --print "$print"; }
run5 "$sot" "$prefix/share/sot/deploy/pendulum.json" >"$work/installed.jsonl" ||
  fail "installed sot run failed"
run5 "$build_sot" "$source/deploy/pendulum.json" >"$work/built.jsonl" || fail "build sot run failed"
[ "$(wc -l <"$work/installed.jsonl")" -eq 5 ] || fail "expected 5 lines: $(cat "$work/installed.jsonl")"
[ "$(grep -o '^{"tick": *[0-9]*' "$work/installed.jsonl" | tr -d ' {"tick:' | tr '\n' ,)" = 0,1,2,3,4, ] ||
  fail "the lines are not ticks 0 to 4: $(cat "$work/installed.jsonl")"
cmp -s "$work/installed.jsonl" "$work/built.jsonl" ||
  fail "installed and built sot differ:"$'\n'"$(diff "$work/installed.jsonl" "$work/built.jsonl")"

# A descriptor outside the prefix: its relative robot path resolves beside it first, then in
# the data folder (share/sot), and SOT_PROJECT_ROOT replaces the latter.
cp "$prefix/share/sot/deploy/pendulum.json" "$work/elsewhere/p.json"
run5 "$sot" p.json >"$work/from_data.jsonl" || fail "sot run p.json failed"
cmp -s "$work/from_data.jsonl" "$work/installed.jsonl" || fail "p.json did not use share/sot/robots"
mkdir -p "$work/root/robots/cartpole" "$work/elsewhere/robots/cartpole"
sed 's/"length": 1.0/"length": 2.0/' "$prefix/share/sot/robots/cartpole/robot.json" \
  >"$work/root/robots/cartpole/robot.json"
grep -q '"length": 2.0' "$work/root/robots/cartpole/robot.json" || fail "robot file edit failed"
SOT_PROJECT_ROOT=$work/root run5 "$sot" p.json >"$work/from_root.jsonl" ||
  fail "sot run with SOT_PROJECT_ROOT failed"
cmp -s "$work/from_root.jsonl" "$work/installed.jsonl" && fail "SOT_PROJECT_ROOT was not used"
cp "$work/root/robots/cartpole/robot.json" "$work/elsewhere/robots/cartpole/robot.json"
run5 "$sot" p.json >"$work/beside.jsonl" || fail "sot run with a robot beside p.json failed"
cmp -s "$work/beside.jsonl" "$work/from_root.jsonl" || fail "the robot beside p.json was not used"

# The dashboard, served from the prefix, by a process whose libsot and plugins are the prefix's
# (found through RPATH $ORIGIN), not the build tree's.
"$sot" run "$prefix/share/sot/deploy/humanoid.json" --port 0 --token t --paused \
  >"$work/serve.txt" 2>&1 &
server=$!
url=""
for _ in $(seq 200); do
  url=$(sed -n 's/^listening: //p' "$work/serve.txt")
  [ -n "$url" ] && break
  kill -0 "$server" 2>/dev/null || fail "sot run exited: $(cat "$work/serve.txt")"
  sleep 0.1
done
[ -n "$url" ] || fail "sot run printed no listening line: $(cat "$work/serve.txt")"
mapped=$(awk '$6 ~ /libsot|\/sot_[a-z0-9_]*\.so/ {print $6}' "/proc/$server/maps" | sort -u)
grep -q "^$prefix/lib/libsot.so" <<<"$mapped" || fail "libsot is not the prefix's: $mapped"
grep -qx "$prefix/lib/sot/plugins/sot_dynamics.so" <<<"$mapped" ||
  fail "the dynamics plugin is not the prefix's: $mapped"
outside=$(grep -v "^$prefix/" <<<"$mapped" || true)
[ -z "$outside" ] || fail "mapped from outside the prefix: $outside"
fetch() {
  python3 -c 'import sys, urllib.request; sys.stdout.write(urllib.request.urlopen(sys.argv[1], timeout=10).read().decode())' "$1"
}
fetch "$url" | grep -q '<title>Stack of Tasks</title>' || fail "GET / is not the dashboard"
fetch "${url}node_modules/three/build/three.module.js" | grep -q 'REVISION' ||
  fail "the dashboard's three package is not served"
kill "$server"
wait "$server" 2>/dev/null || true
server=""
echo "install_test: installed, moved and run from $prefix"
