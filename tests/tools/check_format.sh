#!/usr/bin/env bash
# Fails when a C++ file of the project is not formatted as .clang-format says.
set -u
cd "$(dirname "$0")/../.."
files=$(find framework components web tests -path '*/node_modules' -prune -o \( -name '*.cpp' -o -name '*.hpp' \) -print | sort)
bad=()
for f in $files; do
  clang-format --dry-run -Werror "$f" >/dev/null 2>&1 || bad+=("$f")
done
if [ ${#bad[@]} -gt 0 ]; then
  echo "not clang-formatted (run 'make format'):"
  printf '  %s\n' "${bad[@]}"
  exit 1
fi
echo "format: $(echo "$files" | wc -w) files checked"
