#!/usr/bin/env bash
# Fails when clang-format-14 would change any tracked C++ file (.clang-format: Google, 100 columns).
# Usage: scripts/check_format.sh [--fix]   (--fix rewrites the files instead)
set -euo pipefail
cd "$(dirname "$0")/.."
command -v clang-format-14 > /dev/null || { echo "check_format: error: clang-format-14 not found (scripts/setup.sh installs it)" >&2; exit 2; }
# Tracked and new (untracked, not ignored) files that still exist.
mapfile -t files < <(git ls-files --cached --others --exclude-standard '*.cpp' '*.hpp' '*.h' '*.cc' |
  sort -u | while read -r f; do [ -f "$f" ] && echo "$f"; done)
if [ "${1:-}" = "--fix" ]; then
  clang-format-14 -i "${files[@]}"
  exit 0
fi
if ! clang-format-14 --dry-run -Werror "${files[@]}" 2> /tmp/gaplan_format.$$; then
  grep -E '^[^ ].*(warning|error):' /tmp/gaplan_format.$$ | cut -d: -f1 | sort -u | sed 's/^/check_format: needs clang-format: /' >&2
  rm -f /tmp/gaplan_format.$$
  echo "check_format: run scripts/check_format.sh --fix" >&2
  exit 1
fi
rm -f /tmp/gaplan_format.$$
echo "check_format: ${#files[@]} files clean"
