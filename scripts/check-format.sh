#!/usr/bin/env bash
# Fails, naming the files, when a tracked C++ file differs from what .clang-format makes of it.
# Usage: scripts/check-format.sh [clang-format binary]
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
tool=${1:-clang-format}
cd "$top"
if ! git rev-parse --git-dir >/dev/null 2>&1; then
  echo "check-format: $top is not a git checkout; nothing to check against" >&2
  exit 1
fi
bad=()
while IFS= read -r f; do
  [ -f "$f" ] || continue
  "$tool" --dry-run -Werror "$f" >/dev/null 2>&1 || bad+=("$f")
done < <(git ls-files '*.cpp' '*.hpp' '*.hpp.in')
if [ ${#bad[@]} -gt 0 ]; then
  echo "check-format: these files differ from .clang-format (run: $tool -i FILE):" >&2
  printf '  %s\n' "${bad[@]}" >&2
  exit 1
fi
echo "check-format: every tracked C++ file matches .clang-format"
