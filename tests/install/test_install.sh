#!/usr/bin/env bash
# Installs the build tree into a temporary prefix, then builds and runs
# examples/consumer against it with CMake (find_package) and with pkg-config.
# Usage: test_install.sh BUILD_DIR SOURCE_DIR
set -eu
build="$1"; src="$2"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" > "$tmp/install.log"
for f in bin/gaplan include/gaplan/gaplan.hpp lib/cmake/gaplan/gaplanConfig.cmake lib/pkgconfig/gaplan.pc; do
  [ -e "$tmp/prefix/$f" ] || { echo "FAIL: $f not installed"; exit 1; }
done
"$tmp/prefix/bin/gaplan" --version
# The Python module, when it was built, imports from the prefix.
# (Where it goes, and pip, are python/tests/test_install_paths.py's.)
if ls "$build"/python/gaplan/_gaplan*.so > /dev/null 2>&1; then
  site=$(dirname "$(ls -d "$tmp"/prefix/lib/python3*/*-packages/gaplan)")
  PYTHONPATH="$site" /usr/bin/python3 -c 'import gaplan; print("ok: python", gaplan.__version__)'
fi
gen=(); command -v ninja > /dev/null && gen=(-G Ninja)
cmake -S "$src/examples/consumer" -B "$tmp/consumer" "${gen[@]}" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$tmp/prefix" > "$tmp/configure.log" || { cat "$tmp/configure.log"; exit 1; }
cmake --build "$tmp/consumer" -j 2 > "$tmp/build.log" || { cat "$tmp/build.log"; exit 1; }
"$tmp/consumer/consumer"
if command -v pkg-config > /dev/null; then
  PKG_CONFIG_PATH="$tmp/prefix/lib/pkgconfig" pkg-config --exists gaplan
  # shellcheck disable=SC2046
  c++ -O1 -o "$tmp/consumer-pc" "$src/examples/consumer/main.cpp" \
      $(PKG_CONFIG_PATH="$tmp/prefix/lib/pkgconfig" pkg-config --cflags --libs gaplan)
  "$tmp/consumer-pc" > /dev/null
  echo "ok: pkg-config build runs"
fi
