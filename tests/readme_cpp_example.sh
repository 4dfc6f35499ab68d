#!/usr/bin/env bash
# The README's "Use it from C++" example is the consumer project the package tests build: every
# line of its cmake block is in tests/package/consumer/CMakeLists.txt, every line of its cpp
# block in register_one.cpp (leading spaces aside).
#   readme_cpp_example.sh SOURCE_DIR
set -euo pipefail
source=$1
section=$(sed -n '/^## Use it from C++/,/^## /p' "$source/README.md")
block() { awk -v lang="$1" '$0 == "```" lang {on = 1; next} /^```/ {on = 0} on' <<<"$section"; }
check() {
  local lang=$1 file=$2 lines=0 line
  while IFS= read -r line; do
    line="${line#"${line%%[! ]*}"}"
    [[ -z $line ]] && continue
    lines=$((lines + 1))
    grep -qF -- "$line" "$file" || { echo "README's $lang line not in $file: $line"; exit 1; }
  done < <(block "$lang")
  ((lines)) || { echo "README's Use it from C++ has no $lang block"; exit 1; }
  echo "$lang: $lines lines, all in ${file##*/}"
}
check cmake "$source/tests/package/consumer/CMakeLists.txt"
check cpp "$source/tests/package/consumer/register_one.cpp"
