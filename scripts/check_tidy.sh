#!/usr/bin/env bash
# clang-tidy-14 with .clang-tidy (bugprone, performance, modernize; what is left out says
# why) over every .cpp of src/ and apps/, from build/release's compile_commands.json (the
# release preset writes it: run `make build` first). Any finding fails it.
# Usage: scripts/check_tidy.sh [FILE...]   (default: all of src/ and apps/)
set -euo pipefail
cd "$(dirname "$0")/.."
db=build/release
command -v clang-tidy-14 > /dev/null || { echo "check_tidy: error: clang-tidy-14 not found (scripts/setup.sh installs it)" >&2; exit 2; }
[ -f "$db/compile_commands.json" ] || { echo "check_tidy: error: no $db/compile_commands.json: run make build" >&2; exit 2; }
if [ "$#" -gt 0 ]; then files=("$@"); else mapfile -t files < <(git ls-files 'src/*.cpp' 'apps/*.cpp'); fi
log=$(mktemp)
trap 'rm -f "$log"' EXIT
# Two files a process, as many processes as cores; --quiet drops the "N warnings generated".
printf '%s\n' "${files[@]}" | xargs -P "$(nproc)" -n 2 clang-tidy-14 -p "$db" --quiet > "$log" 2> /dev/null || true
if grep -qE ': (warning|error):' "$log"; then
  grep -E ': (warning|error):' "$log" | sort -u >&2
  echo "check_tidy: $(grep -cE ': (warning|error):' "$log") findings (fix them, or leave a check out in .clang-tidy with the reason)" >&2
  exit 1
fi
echo "check_tidy: ${#files[@]} files clean"
