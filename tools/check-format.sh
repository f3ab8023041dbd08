#!/usr/bin/env bash
# Fails, listing the files, if a C++ file of the repository is not as .clang-format writes it.
# `make format` rewrites them. Run by ctest (the test `format`), so CI checks it.
set -euo pipefail
cd "$(dirname "$0")/.."
if git rev-parse --git-dir > /dev/null 2>&1; then
  mapfile -t files < <(git ls-files '*.cpp' '*.h' '*.c')
else
  mapfile -t files < <(find app core widgets tests bench -name '*.cpp' -o -name '*.h' -o -name '*.c')
fi
bad=()
for f in "${files[@]}"; do
  [[ -f "$f" ]] || continue
  clang-format --dry-run -Werror "$f" > /dev/null 2>&1 || bad+=("$f")
done
if ((${#bad[@]})); then
  echo "not formatted (run: make format):"
  printf '  %s\n' "${bad[@]}"
  exit 1
fi
echo "${#files[@]} files formatted as .clang-format says"
