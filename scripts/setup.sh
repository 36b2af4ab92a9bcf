#!/usr/bin/env bash
# Installs the missing Debian packages (quietly, and only when something is missing), then configures and
# builds cropcloud (Release) into build/. Shared by run.sh and test.sh.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

mapfile -t wanted < <(grep -v '^\s*#' scripts/packages.txt | sed '/^\s*$/d')
missing=()
for p in "${wanted[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "cropcloud: installing ${#missing[@]} missing packages: ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# Clones in other folders (CI) reuse the compiler cache: ccache rewrites paths under the root to relative ones.
export CCACHE_BASEDIR="$root"
jobs="${CROPCLOUD_JOBS:-$(nproc)}"
# Quiet when configuring works; on failure configure again so the error shows.
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release ${CROPCLOUD_CMAKE_ARGS:-} >/dev/null \
  || cmake -S . -B build -DCMAKE_BUILD_TYPE=Release ${CROPCLOUD_CMAKE_ARGS:-}
cmake --build build -j "$jobs"
