#!/usr/bin/env bash
# The loader's limits on inputs too big for tests/data (issue 14.6, 14.8): each is
# made here, refused with one line naming the pointer and the limit, within 60 s
# and 2 GB (peak RSS from /usr/bin/time when it is there). Usage: run_loader_limit_tests.sh GAPLAN
set -u
g="$1"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fails=0
check() { if ! eval "$2"; then echo "FAIL: $1"; fails=$((fails+1)); else echo "ok: $1"; fi; }
H='{"format": "gaplan-scenario/1", "world": {"min": [0, 0], "max": [100, 100]}, "robot": {"start": [5.5, 50], "goal": [94.5, 50]}, "max_steps": 1'
measure=()
[ -x /usr/bin/time ] && measure=(/usr/bin/time -f %M -o "$tmp/rss")
# Under a sanitizer the peak RSS is mostly its shadow memory: checked in plain builds only.
# Its runs are several times slower too (the 10^8 values took 60 s under ASan on a loaded
# machine): the time limit is a guard against a hang, not a benchmark, so it is wider.
limit=60
[ -n "${ASAN_OPTIONS:-}${TSAN_OPTIONS:-}" ] && { measure=(); limit=240; }
# refused NAME FILE WANT: exit 2, one line holding WANT, within the time limit and 2 GB, no trace.
refused() {
  local start=$SECONDS
  timeout $limit "${measure[@]}" "$g" run "$2" --trace "$tmp/t.jsonl" > "$tmp/out" 2> "$tmp/err"; local rc=$?
  local secs=$((SECONDS - start)); rss=0
  [ -s "$tmp/rss" ] && rss=$(tail -1 "$tmp/rss")
  echo "  $1: ${secs} s, peak ${rss} KB"
  check "$1: exit 2" '[ $rc -eq 2 ]'
  want="$3"
  check "$1: one line: $3" '[ "$(wc -l < "$tmp/err")" -eq 1 ] && grep -qF -- "$want" "$tmp/err"'
  check "$1: under 2 GB" '[ "$rss" -lt 2097152 ]'
  check "$1: no output" '[ ! -e "$tmp/t.jsonl" ] && [ ! -s "$tmp/out" ]'
  rm -f "$2" "$tmp/rss"
}
py() { python3 -c "$1" > "$2"; }
py "import sys; sys.stdout.write('$H' + ', \"name\": \"' + 'a' * (2 << 20) + '\"}')" "$tmp/long_string.json"
refused "a 2 MiB string" "$tmp/long_string.json" 'long_string.json: /name: a string longer than 1048576 bytes (the limit)'
py "import sys; sys.stdout.write('$H' + ', \"' + 'k' * (2 << 20) + '\": 1}')" "$tmp/long_key.json"
refused "a 2 MiB key" "$tmp/long_key.json" 'long_key.json: /: a key longer than 1048576 bytes (the limit)'
py "import sys; sys.stdout.write('$H' + ', \"time_step\": 1' + '0' * (2 << 20) + '}')" "$tmp/long_number.json"
refused "a 2 MiB number" "$tmp/long_number.json" 'long_number.json: /time_step: a number longer than 1048576 bytes (the limit)'
py "import sys; sys.stdout.write('$H' + ' ' * (2 << 20) + '}')" "$tmp/white.json"
refused "2 MiB of white space" "$tmp/white.json" 'white.json: /: more than 1048576 bytes of white space, brackets and commas in a row (the limit)'
py "import sys; sys.stdout.write('$H' + ', \"obstacles\": [{\"radius\": 1, \"track\": [[0, 1, 1]' + ',[]' * (1 << 20) + ']}]}')" "$tmp/empty_rows.json"
refused "a million empty rows" "$tmp/empty_rows.json" 'more than 1048576 bytes of white space, brackets and commas in a row (the limit)'
# 10^8 + 1 values in an array nobody reads: the values limit (was 22 GB as a DOM).
py "import sys
sys.stdout.write('$H' + ', \"name\": [')
c = '1,' * 1000000
for _ in range(100): sys.stdout.write(c)
sys.stdout.write('1]}')" "$tmp/name_array.json"
refused "10^8 values in /name" "$tmp/name_array.json" 'name_array.json: /name/99999982: more than 100000000 JSON values (the limit)'
# One track of 10^7 + 1 points (20 M took 3.8 GB before).
py "import sys
sys.stdout.write('$H' + ', \"obstacles\": [{\"radius\": 1, \"track\": [')
for k in range(100):
    sys.stdout.write(''.join('[%d,0,0],' % i for i in range(k * 100000, (k + 1) * 100000)))
sys.stdout.write('[10000000,0,0]]}]}')" "$tmp/track.json"
refused "a track of 10^7 + 1 points" "$tmp/track.json" 'track.json: /obstacles/0/track: has 10000001 points, more than the limit 10000000'
# Seeds and max-steps on the command line agree with the file's limits.
"$g" gen --seed 1 > "$tmp/s.json"
for cmd in "run $tmp/s.json --seed -1" "run $tmp/s.json --seed 9223372036854775808" "gen --seed -1" "bench --runs 1 --seed -1"; do
  $g $cmd > "$tmp/out" 2> "$tmp/err"; rc=$?
  check "$cmd: refused" '[ $rc -eq 2 ] && grep -qx "error: --seed: must be an integer in \[0, 9223372036854775807\] (got .*)" "$tmp/err" && [ ! -s "$tmp/out" ]'
done
"$g" run "$tmp/s.json" --seed 9223372036854775807 --quiet > /dev/null 2> "$tmp/err"; rc=$?
check "run --seed 2^63-1 accepted" '[ $rc -eq 0 ]'
"$g" gen --max-steps 10000001 > "$tmp/out" 2> "$tmp/err"; rc=$?
check "gen --max-steps 10^7+1 refused as run would" '[ $rc -eq 2 ] && grep -q "max-steps" "$tmp/err" && [ ! -s "$tmp/out" ]'
"$g" gen --max-steps 10000000 > "$tmp/big.json" && "$g" run "$tmp/big.json" --help > /dev/null
check "gen --max-steps 10^7 loads" '"$g" gen --max-steps 10000000 | grep -q "\"max_steps\": 10000000"'
[ $fails -eq 0 ] || { echo "$fails failures"; exit 1; }
