#!/usr/bin/env bash
# Builds the libFuzzer targets (clang 14, -fsanitize=fuzzer,address,undefined) in
# build/fuzz and runs each for a fixed time on a seed corpus made from tests/data.
# Usage: scripts/fuzz.sh [SECONDS_PER_TARGET]   (default 45). Exits 1 on any crash;
# the crashing input is left in build/fuzz/artifacts/ (make it a test in tests/data/bad).
set -euo pipefail
cd "$(dirname "$0")/.."
secs="${1:-45}"
out=build/fuzz
cmake -S fuzz -B "$out" -G Ninja -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo > /dev/null
cmake --build "$out" -j 2
mkdir -p "$out/artifacts" "$out/seeds"
# Seeds: every bad input, the small versions of the loader attacks, and generated
# paper scenarios (small and medium).
cp tests/data/bad/*.json "$out/seeds/"
cp tests/data/attacks/*.json "$out/seeds/"
for f in tests/data/*.json; do [ -e "$f" ] && cp "$f" "$out/seeds/"; done
g=build/rel-h2/apps/gaplan
[ -x "$g" ] || g=build/release/apps/gaplan
if [ -x "$g" ]; then
  for n in 0 5 20; do "$g" gen --suite table1 --obstacles $n --seed 1 --run 0 > "$out/seeds/gen_$n.json"; done
fi
status=0
# Every target fuzz/CMakeLists.txt builds: one per fuzz/fuzz_*.cpp.
targets=()
for src in fuzz/fuzz_*.cpp; do targets+=("$(basename "$src" .cpp)"); done
[ ${#targets[@]} -gt 0 ] || { echo "fuzz: no targets in fuzz/"; exit 1; }
for t in "${targets[@]}"; do
  [ -x "$out/$t" ] || { echo "fuzz: $t was not built"; status=1; continue; }
  mkdir -p "$out/corpus-$t"
  echo "fuzz: $t for ${secs}s"
  if ! "$out/$t" "$out/corpus-$t" "$out/seeds" -max_total_time="$secs" -max_len=65536 -rss_limit_mb=2048 \
       -timeout=20 -print_final_stats=1 -artifact_prefix="$out/artifacts/$t-" 2> "$out/$t.log"; then
    echo "fuzz: $t FAILED (see $out/$t.log and $out/artifacts/)"; tail -40 "$out/$t.log"; status=1
  fi
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$out/$t.log" | sed "s/^/fuzz: $t /" || true
done
exit $status
