#!/usr/bin/env bash
# Mutation check (issue 27.5): applies each mutant of scripts/mutants/mutants.txt to the
# source, one at a time, rebuilds only gaplan_tests (ninja recompiles the one file the
# mutant touches and relinks), runs the tests named to kill it and expects them to fail.
# Prints KILLED or SURVIVED per mutant and the kill rate; exits non-zero when a mutant
# survives, does not apply exactly once (stale), or does not compile.
#
#   scripts/mutants.sh [NAME...]     (default: every mutant; `make mutants`)
#
# The mutated file is restored on exit, interrupted or not. JOBS (default 2) caps the
# build's jobs; BUILD_DIR (default build/release) is the preset's tree.
set -euo pipefail
cd "$(dirname "$0")/.."
LIST=scripts/mutants/mutants.txt
BUILD_DIR=${BUILD_DIR:-build/release}
JOBS=${JOBS:-2}
TESTS="$BUILD_DIR/tests/gaplan_tests"
LOGS="$BUILD_DIR/mutants"
mkdir -p "$LOGS"

# The records as lines name<TAB>file<TAB>kill, and the replacement by name (python: the
# exact-once substring check).
records() {
  python3 - "$LIST" "$@" <<'PY'
import sys
recs, cur = [], {}
for line in open(sys.argv[1]).read().split("\n") + [""]:
    if line.startswith("#"):
        continue
    if not line.strip():
        if cur:
            recs.append(cur)
        cur = {}
        continue
    key, _, val = line.partition(": ")
    cur[key] = val
want = sys.argv[2:]
names = [r["name"] for r in recs]
for w in want:
    if w not in names:
        sys.exit(f"mutants: no mutant named {w}")
bad = 0
for r in recs:
    if want and r["name"] not in want:
        continue
    missing = [k for k in ("name", "file", "what", "old", "new", "kill") if k not in r]
    if missing:
        print(f"mutants: {r.get('name', '?')}: no {', '.join(missing)}", file=sys.stderr)
        bad += 1
        continue
    n = open(r["file"]).read().count(r["old"].replace("\\n", "\n"))
    if n != 1:
        print(f"mutants: {r['name']}: `old` occurs {n} times in {r['file']} (stale mutant)",
              file=sys.stderr)
        bad += 1
    print(f"{r['name']}\t{r['file']}\t{r['kill']}")
sys.exit(1 if bad else 0)
PY
}

apply_mutant() {  # name file
  python3 - "$LIST" "$1" "$2" <<'PY'
import sys
recs, cur = {}, {}
for line in open(sys.argv[1]).read().split("\n") + [""]:
    if line.startswith("#"):
        continue
    if not line.strip():
        if cur:
            recs[cur["name"]] = cur
        cur = {}
        continue
    key, _, val = line.partition(": ")
    cur[key] = val
r = recs[sys.argv[2]]
old, new = r["old"].replace("\\n", "\n"), r["new"].replace("\\n", "\n")
text = open(sys.argv[3]).read()
assert text.count(old) == 1, r["name"]
open(sys.argv[3], "w").write(text.replace(old, new))
PY
}

BACKUP=$(mktemp)
MUTATED=""
restore() {
  if [[ -n "$MUTATED" ]]; then
    cat "$BACKUP" > "$MUTATED"  # a fresh mtime: ninja rebuilds the original
    MUTATED=""
  fi
}
trap 'restore; rm -f "$BACKUP"' EXIT
trap 'restore; exit 130' INT TERM

build() { cmake --build "$BUILD_DIR" --target gaplan_tests -j "$JOBS" > "$1" 2>&1; }

start=$(date +%s)
table=$(records "$@") || { echo "mutants: fix the stale mutants above first"; exit 2; }
[[ -d "$BUILD_DIR" ]] || cmake --preset release > /dev/null

# The kill tests must pass on the unmutated tree, else a failure says nothing.
filters=$(cut -f3 <<< "$table" | paste -sd: -)
build "$LOGS/unmutated.build.log" || { echo "mutants: the unmutated tree does not build"; exit 2; }
if ! "$TESTS" --gtest_filter="$filters" > "$LOGS/unmutated.test.log" 2>&1; then
  echo "mutants: the kill tests fail on the unmutated tree ($LOGS/unmutated.test.log)"
  exit 2
fi

total=0 killed=0 failed=()
while IFS=$'\t' read -r name file kill; do
  total=$((total + 1))
  cp "$file" "$BACKUP"
  MUTATED=$file
  apply_mutant "$name" "$file"
  t0=$(date +%s)
  if ! build "$LOGS/$name.build.log"; then
    verdict="NO BUILD"
    failed+=("$name")
  elif timeout 600 "$TESTS" --gtest_filter="$kill" > "$LOGS/$name.test.log" 2>&1; then
    verdict=SURVIVED
    failed+=("$name")
  else
    verdict=KILLED
    killed=$((killed + 1))
  fi
  restore
  printf '%-34s %-9s %4ss  %s  [%s]\n' "$name" "$verdict" $(($(date +%s) - t0)) "$file" "$kill"
done <<< "$table"

# Leave the build as the tree is (ccache makes this quick).
build "$LOGS/restored.build.log" || echo "mutants: the restored tree does not build"
echo "killed $killed of $total mutants ($((100 * killed / total))%) in $(($(date +%s) - start)) s"
if ((${#failed[@]})); then
  echo "not killed: ${failed[*]} (logs in $LOGS)"
  exit 1
fi
