#!/usr/bin/env bash
# The replay-page browser test (ctest: browser_replay). Usage: run_browser_test.sh GAPLAN
# Skips (exit 77) when chromium, node or playwright-core is missing; scripts/setup.sh installs them.
set -u
g="$1"; here="$(cd "$(dirname "$0")" && pwd)"
for need in /usr/bin/chromium "$(command -v node || echo /nonexistent/node)" "$here/node_modules/playwright-core/package.json"; do
  if [ ! -e "$need" ]; then echo "SKIP: $need is missing (run scripts/setup.sh)"; exit 77; fi
done
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
"$g" gen --obstacles 20 --seed 2 > "$tmp/s.json" || exit 1
"$g" run "$tmp/s.json" --html "$tmp/replay.html" --quiet > /dev/null || exit 1
"$g" gen --obstacles 20 --seed 2 --sensing noisy > "$tmp/noisy.json" || exit 1
"$g" run "$tmp/noisy.json" --html "$tmp/noisy.html" --quiet > /dev/null || exit 1
if grep -qiE '(src|href)="(https?:)?//' "$tmp/replay.html"; then echo "FAIL: the page links an external resource"; exit 1; fi
timeout 120 node "$here/replay_test.js" "$tmp/replay.html" "$tmp/noisy.html"
