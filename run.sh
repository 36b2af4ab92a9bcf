#!/usr/bin/env bash
# ./run.sh [MAP]: set up (packages, build) and open the cropcloud GUI on MAP or on the bundled demo map.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
"$root/scripts/setup.sh"
map="${1:-$root/build/demo/demo-wheat-plots.las}"
exec "$root/build/bin/cropcloud" "$map"
