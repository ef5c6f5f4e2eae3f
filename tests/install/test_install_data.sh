#!/usr/bin/env bash
# An installed gaplan runs every suite from any folder (issue 24): installs the build tree
# into a temporary prefix, then, from an empty temporary folder outside the source tree
# and with only PREFIX/bin on PATH, runs `gen` and a one-run `bench` of every suite that
# `gen --help` and `bench --help` list, `bench --suite crowds --runs 1`, and the installed
# Python package's crowd window. Then the lookup's two other ends: with the prefix's
# share/ gone, the CLI and Python say what they searched (exit 2, one `error:` line); and a
# tree laid out as a clone (data/, build/release/apps/gaplan) with nothing beside it runs
# the crowds from its own data/.
# Usage: test_install_data.sh BUILD_DIR SOURCE_DIR
set -eu
build="$1"; src="$2"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
case "$tmp" in "$src"/*) echo "FAIL: $tmp is inside the source tree"; exit 1 ;; esac
prefix="$tmp/prefix"
cmake --install "$build" --prefix "$prefix" > "$tmp/install.log"
share="$prefix/share/gaplan"
for f in data/pedestrians/{biwi_eth,biwi_hotel,crowds_zara01,crowds_zara02,students003}.txt \
         data/pedestrians/README.md data/pedestrians/LICENSE data/maps/rooms.yaml data/maps/rooms.pgm \
         examples/consumer/CMakeLists.txt examples/consumer/main.cpp; do
  [ -f "$share/$f" ] || { echo "FAIL: share/gaplan/$f not installed"; exit 1; }
done

fail() { echo "FAIL: $*"; exit 1; }
# gaplan with nothing but PREFIX/bin on PATH (env -i: no other variable either).
g() { env -i PATH="$prefix/bin" HOME="$tmp" gaplan "$@"; }
mkdir "$tmp/empty"; cd "$tmp/empty"

suites() {  # the --suite choices of a subcommand's help: "--suite TEXT:{a,b,c}=a"
  g "$1" --help | grep -o -e '--suite TEXT:{[^}]*}' | sed 's/.*{//; s/}//; s/,/ /g'
}
gen_suites=$(suites gen); bench_suites=$(suites bench)
[ -n "$gen_suites" ] && [ -n "$bench_suites" ] || fail "no suites in gen --help / bench --help"
for s in $gen_suites; do
  extra=(); [ "$s" = crowds ] && extra=(--scene biwi_eth)
  g gen --suite "$s" "${extra[@]}" --out "$s.json" || fail "gen --suite $s"
  g run "$s.json" --planner straight --json > "$s.run.json" || fail "run of gen --suite $s"
  grep -q '"steps":[1-9]' "$s.run.json" || fail "run of gen --suite $s: no steps"
done
for s in $bench_suites; do
  g bench --suite "$s" --runs 1 --planner straight --quiet --json "$s.bench.json" > /dev/null ||
    fail "bench --suite $s --runs 1"
done
g bench --suite crowds --runs 1 --quiet --json crowds.ga.json > crowds.txt || fail "bench --suite crowds --runs 1"
/usr/bin/python3 - crowds.ga.json << 'EOF'
import json, sys
rows = json.load(open(sys.argv[1]))["planners"]["ga"]["rows"]
assert [r["label"] for r in rows] == ["biwi_eth", "biwi_hotel", "crowds_zara01", "crowds_zara02", "students003"], rows
assert all(r["count"] == 1 for r in rows), rows
EOF
# What was read is the install's, not a source tree's.
g gen --suite rooms | grep -q "\"static_map\": \"$share/data/maps/rooms.yaml\"" || fail "rooms: not the installed map"
set +e
g import-tracks nosuch --from 0 --to 1 > out 2> err; rc=$?
set -e
[ $rc -eq 2 ] && [ "$(cat err)" = "error: nosuch: cannot read: no such file here or in $share/data/pedestrians" ] ||
  fail "import-tracks nosuch: rc $rc, $(cat err)"
g import-tracks students003 --from 100 --to 130 > window.json
g tracker-error --noise 0 | grep -q '^| students003 | 0 |' || fail "tracker-error"
echo "ok: gen of $gen_suites; bench --runs 1 of $bench_suites; bench --suite crowds --runs 1"

# The Python package installed there loads a crowd window from the installed data.
if ls "$build"/python/gaplan/_gaplan*.so > /dev/null 2>&1; then
  site=$(dirname "$(ls -d "$prefix"/lib/python3*/*-packages/gaplan)")
  env -i PYTHONPATH="$site" /usr/bin/python3 - "$share" << 'EOF'
import json, sys
import gaplan
share = sys.argv[1]
assert gaplan.__file__.startswith(share.rsplit("/share/", 1)[0]), gaplan.__file__
w = gaplan.crowd_window("students003", 100, 130)
assert w == json.load(open("window.json")), "not what the installed import-tracks writes"
assert len(w["obstacles"]) > 10 and gaplan.run(w, planner="straight")["steps"] > 0
try:
    gaplan.crowd_window("nosuch", 0, 1)
    raise SystemExit("nosuch: no error")
except ValueError as e:
    assert str(e) == f"nosuch: cannot read: no such file here or in {share}/data/pedestrians", e
print("ok: python crowd window of", len(w["obstacles"]), "pedestrians")
EOF
fi

# Without share/ beside it, the installed gaplan finds no data at all (no source tree's, no
# folder beside or above one) and names exactly where it looked.
mv "$prefix/share" "$prefix/share.off"
set +e
g bench --suite crowds --runs 1 --quiet > out 2> err; rc=$?
set -e
want="error: no data/pedestrians: searched $share/data/pedestrians (beside the gaplan executable), then data/pedestrians in $prefix/bin and every folder above it (a source tree); give --data DIR"
[ $rc -eq 2 ] && [ "$(cat err)" = "$want" ] && [ ! -s out ] || fail "crowds without share/: rc $rc, $(cat err)"
set +e
g gen --suite rooms > out 2> err; rc=$?
set -e
[ $rc -eq 2 ] && grep -q "^error: no data/maps: searched $share/data/maps " err && [ "$(wc -l < err)" -eq 1 ] ||
  fail "rooms without share/: rc $rc, $(cat err)"
if [ -n "${site:-}" ]; then
  env -i PYTHONPATH="$site" /usr/bin/python3 - "$share" "$site/gaplan" << 'EOF'
import sys
import gaplan
share, here = sys.argv[1:]
try:
    gaplan.crowd_window("students003", 100, 130)
    raise SystemExit("no error without share/")
except ValueError as e:
    assert str(e) == (f"no data/pedestrians: searched {share}/data/pedestrians (beside the installed package), "
                      f"then data/pedestrians in {here} and every folder above it (a source tree); give data=DIR"), e
EOF
fi
mv "$prefix/share.off" "$prefix/share"
echo "ok: without share/ the CLI and Python name what they searched"

# A clone with nothing beside it: its binary reads the clone's data/.
clone="$tmp/clone"
mkdir -p "$clone/build/release/apps"
cp -r "$src/data" "$clone/data"
cp "$build/apps/gaplan" "$clone/build/release/apps/gaplan"
env -i PATH="$clone/build/release/apps" gaplan bench --suite crowds --runs 1 --planner straight --quiet > /dev/null ||
  fail "a clone's gaplan: bench --suite crowds --runs 1"
set +e
env -i PATH="$clone/build/release/apps" gaplan import-tracks nosuch --from 0 --to 1 2> err; rc=$?
set -e
[ $rc -eq 2 ] && [ "$(cat err)" = "error: nosuch: cannot read: no such file here or in $clone/data/pedestrians" ] ||
  fail "a clone's gaplan: rc $rc, $(cat err)"
echo "ok: a clone with nothing beside it runs the crowds from its own data/"
