#!/usr/bin/env bash
# scripts/check_source_names.sh [ROOT]: fails when a source file of app/ shares its base name with one of core/
# (issue 15: a reader should never wonder which `ground` is open; the CLI's subcommands are app/cli/cmd_NAME.cpp).
set -euo pipefail
root="${1:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)}"
names() { find "$root/$1" -type f \( -name '*.cpp' -o -name '*.h' \) -exec basename {} \; | sed 's/\.[^.]*$//' | sort -u; }
clash="$(comm -12 <(names app) <(names core))"
if [ -n "$clash" ]; then
  echo "check_source_names: these base names are in both app/ and core/ (rename the app/ file):" >&2
  echo "$clash" >&2
  exit 1
fi
echo "check_source_names: no base name shared by app/ and core/"
