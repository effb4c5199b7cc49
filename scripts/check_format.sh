#!/usr/bin/env bash
# Every C++ source and header tracked by git is formatted as .clang-format says: lists the
# files clang-format would change and exits 1 if there is one (0 when all are formatted).
#   scripts/check_format.sh [CLANG_FORMAT]      (default: clang-format on PATH)
# To apply the format: clang-format -i $(git ls-files '*.cpp' '*.hpp')
set -euo pipefail
cd "$(dirname "$0")/.."
tool=${1:-clang-format}
command -v "$tool" > /dev/null || { echo "check_format: $tool not found (Debian package clang-format)" >&2; exit 2; }
mapfile -t files < <(git ls-files '*.cpp' '*.hpp')
bad=()
for f in "${files[@]}"; do
  "$tool" --style=file "$f" | cmp -s - "$f" || bad+=("$f")
done
if ((${#bad[@]} > 0)); then
  echo "check_format: ${#bad[@]} of ${#files[@]} files differ from .clang-format ($("$tool" --version | head -1)):"
  printf '  %s\n' "${bad[@]}"
  echo "apply with: clang-format -i FILE..."
  exit 1
fi
echo "check_format: ${#files[@]} files formatted as .clang-format says"
