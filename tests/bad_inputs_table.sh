#!/usr/bin/env bash
# Checks docs/bad-inputs.md against the suite: every test its table names must be a CTest test
# of this build (so a renamed or deleted test cannot leave a stale row), and the table must have
# at least MIN_ROWS rows. The Python module's tests (python.*) are required only of a build that
# has the module (the sanitized build has none).
set -euo pipefail
table="$1" build="$2" min_rows="$3"
known=$(ctest --test-dir "$build" -N | sed -n 's/^ *Test *#[0-9]*: //p' | sort -u)
has_python=0
if grep -q '^python\.' <<<"$known"; then has_python=1; fi
rows=0 missing=0
while IFS= read -r name; do
  rows=$((rows + 1))
  if [[ $name == python.* && $has_python == 0 ]]; then continue; fi
  if ! grep -qxF -- "$name" <<<"$known"; then
    echo "$table: the test '$name' is not in the suite" >&2
    missing=$((missing + 1))
  fi
done < <(grep -E '^\| .* \| `[^`]+` \|$' "$table" | sed -E 's/.*\| `([^`]+)` \|$/\1/')
echo "$table: $rows rows, $missing naming no test"
if ((missing > 0)); then exit 1; fi
if ((rows < min_rows)); then echo "$table: $rows rows, fewer than $min_rows" >&2; exit 1; fi
