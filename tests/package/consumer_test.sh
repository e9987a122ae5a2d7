#!/usr/bin/env bash
# The installed package, used as a lab would: install bboe into a fresh prefix, build
# examples/custom_strategy against it from a clean folder, then plan the shipped easy scenario
# with the example's own strategy, both linked into its program and through `bboe --plugin`,
# and validate. Usage: consumer_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1
source=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
easy=$source/experiments/scenarios/easy.yaml

cmake --install "$build" --prefix "$work/prefix" >/dev/null
cmake -S "$source/examples/custom_strategy" -B "$work/example" -DCMAKE_PREFIX_PATH="$work/prefix" \
      -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/example" -j2 >/dev/null

echo "== linked in"
"$work/example/best_few_planner" "$easy" 1

echo "== as a plug-in of the installed bboe"
bboe=$work/prefix/bin/bboe
plugin=$work/example/libbest_few_plugin.so
"$bboe" --plugin "$plugin" list >"$work/list"
grep -q "^  bboe_best_few " "$work/list"
grep -q "^      width " "$work/list"
"$bboe" --plugin "$plugin" plan "$easy" --planner bboe_best_few --param width=4 --seed 2 --out "$work/solution.json"
"$bboe" validate "$easy" "$work/solution.json"

echo "== a missing file, and a library that is no plug-in, are refused with one line and exit 2"
refused() {  # refused PLUGIN MESSAGE
  set +e
  "$bboe" --plugin "$1" list >/dev/null 2>"$work/err"
  local code=$?
  set -e
  [ "$code" -eq 2 ] || { echo "--plugin $1: exit $code, expected 2"; exit 1; }
  [ "$(wc -l <"$work/err")" -eq 1 ] && grep -q "^error: --plugin: .*$2" "$work/err" || { cat "$work/err"; exit 1; }
}
refused "$work/prefix/lib/does-not-exist.so" "no such file"
refused "$(ldd "$bboe" | awk '/libfmt/ {print $3}')" "defines no bboe_register_plugin"
echo "consumer test passed"
