#!/usr/bin/env bash
# Every SHR_ environment variable the code reads (a "SHR_..." string in core/, app/, ui/) is
# listed in the README's Environment section and in the --help of both programs.
#   environment_documented.sh SOURCE_DIR SHR SHR_STUDIO
set -euo pipefail
source=$1 shr=$2 studio=$3
names=$(grep -rhoE '"SHR_[A-Z0-9_]+"' "$source"/core "$source"/app "$source"/ui --include=*.cpp --include=*.h | tr -d '"' | sort -u)
readme=$(sed -n '/^## Environment/,/^## /p' "$source/README.md")
shr_help=$("$shr" --help)
studio_help=$("$studio" --help)
missing=0
for name in $names; do
  for place in README shr shr-studio; do
    case $place in
      README) text=$readme ;;
      shr) text=$shr_help ;;
      shr-studio) text=$studio_help ;;
    esac
    if ! grep -q "$name" <<<"$text"; then
      echo "$name: read by the code, not in the $place's Environment list"
      missing=1
    fi
  done
done
((missing)) || echo "$(wc -w <<<"$names") variables, each in the README and both --help"
exit $missing
