#!/usr/bin/env sh
# Copies dataset FROM to TO with one entry, ENTRY.json, made degenerate for the registration:
# its maps' provenance names a visibility model that judges only the FPs VISIBLE (a list of
# indices) visible, whatever their maps say; the model is written beside TO, as TO.visibility.json.
set -eu
from="$1" to="$2" entry="$3" visible="$4"
rm -rf "$to"
cp -r "$from" "$to"
zeta=""
for k in $(seq 0 18); do
  z=0
  for v in $visible; do [ "$k" = "$v" ] && z=1e30; done  # above any ratio: visible
  zeta="$zeta${zeta:+, }$z"
done
cat > "$to.visibility.json" <<JSON
{"format": "shr-visibility", "version": 1, "epsilon1": 0.1, "t2": 0.45,
 "visible": {"mean": [0, 0], "covariance": [[1, 0], [0, 1]]},
 "occluded": {"mean": [0, 0], "covariance": [[1, 0], [0, 1]]},
 "zeta": [$zeta]}
JSON
sed -i "s|^ \"provenance\": {\$| \"provenance\": {\"maps\": {\"visibility\": \"$to.visibility.json\"},|" "$to/$entry.json"
grep -qF "$to.visibility.json" "$to/$entry.json"
