#!/usr/bin/env bash
# Runs clang-tidy (checks in .clang-tidy) over the framework, component and web sources, using the
# build's compile_commands.json. Usage: run_clang_tidy.sh BUILD_DIR
set -u
build=${1:?usage: run_clang_tidy.sh BUILD_DIR}
cd "$(dirname "$0")/../.."
files=$(find framework components web -path '*/node_modules' -prune -o -name '*.cpp' -print | sort)
jobs=$(nproc 2>/dev/null || echo 2)
echo "$files" | xargs -P "$jobs" -n 1 clang-tidy -p "$build" --quiet 2>/dev/null >"$build/clang-tidy.log"
status=$?
grep -E 'warning:|error:' "$build/clang-tidy.log" && status=1
echo "clang-tidy: $(echo "$files" | wc -w) files checked"
exit $status
