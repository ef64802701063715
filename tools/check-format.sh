#!/usr/bin/env bash
# Every tracked C++ source as clang-format (the repository's .clang-format) would write it.
# Prints each file that differs and fails; `clang-format -i FILE` mends one.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files '*.cpp' '*.hpp' '*.h' '*.cc')
else  # a tree without its history: the sources' folders, not build outputs
  mapfile -t files < <(find libommgps plugin python tests tools ui -type f \
    \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' -o -name '*.cc' \) 2>/dev/null | sort)
fi
# One clang-format for every file: it names each line it would change, and fails.
if ! report=$(clang-format --dry-run --Werror "${files[@]}" 2>&1); then
  grep -o '^[^:]*:[0-9]*:[0-9]*: error' <<<"$report" | cut -d: -f1 | sort -u |
    sed 's/^/check-format: not as clang-format writes it: /' >&2
  exit 1
fi
echo "check-format: ${#files[@]} files as clang-format writes them"
