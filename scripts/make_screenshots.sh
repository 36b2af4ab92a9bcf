#!/usr/bin/env bash
# scripts/make_screenshots.sh [--bin DIR] [--check PNG_CHECK] [OUT_DIR]
# Regenerates every screenshot of the user guide (docs/) and the README from the synthetic scenes, so none of them
# goes stale: cropcloud-cli synth writes each scene, the CLI computes what the picture shows (the plot grid), a
# small project file carries the overlays (plot grid, tree centres, z-ref), and `cropcloud --screenshot` renders.
# OUT_DIR defaults to docs/screenshots; DIR (the binaries) to build/bin. --check runs PNG_CHECK (tests/ui/
# png_check.cpp) on every picture and checks that each picture docs/*.md and README.md show is made here; the
# docs_screenshots CTest test does that into a scratch folder.
# Without a display it runs itself under xvfb-run; exits 77 when neither exists.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="$root/build/bin" check="" out="$root/docs/screenshots"
while [ $# -gt 0 ]; do
  case "$1" in
    --bin) bin="$2"; shift 2 ;;
    --check) check="$2"; shift 2 ;;
    -h|--help) sed -n '2,9p' "${BASH_SOURCE[0]}"; exit 0 ;;
    *) out="$1"; shift ;;
  esac
done
if [ -z "${DISPLAY:-}" ]; then
  command -v xvfb-run >/dev/null || { echo "make_screenshots: no display and no xvfb-run: skipped"; exit 77; }
  exec xvfb-run -a -s "-screen 0 1600x1000x24" "${BASH_SOURCE[0]}" --bin "$bin" ${check:+--check "$check"} "$out"
fi
cli="$bin/cropcloud-cli" gui="$bin/cropcloud"
[ -x "$cli" ] && [ -x "$gui" ] || { echo "make_screenshots: build cropcloud and cropcloud-cli first ($bin)" >&2; exit 1; }
mkdir -p "$out"
out="$(cd "$out" && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
# Settings (recent files, window state) of these runs stay out of the user's own.
export XDG_CONFIG_HOME="$work/config" XDG_DATA_HOME="$work/data" XDG_CACHE_HOME="$work/cache"

# shot NAME [cropcloud options] MAP [PROJECT]
shot() {
  local name="$1"
  shift
  "$gui" --screenshot "$out/$name.png" "$@" 2> "$work/$name.log" || { cat "$work/$name.log" >&2; return 1; }
  if [ -n "$check" ]; then "$check" "$out/$name.png"; fi
  echo "make_screenshots: $name.png"
}
synth() { "$cli" synth "$@" 2> /dev/null; }
# project FILE MAP ZREF_JSON TREES_JSON [PLOT_GRID_FILE]: a .cropcloud file as the desktop app saves it.
project() {
  {
    printf '{"schema_version": 1, "maps": ["%s"], "zref": %s, "trees": %s, "active_furrow": 1' "$2" "$3" "$4"
    if [ -n "${5:-}" ]; then printf ', "plot_grid": '; cat "$5"; fi
    printf ', "selections": [], "annotations": [], "parameters": {}}\n'
  } > "$1"
}
ground_auto='{"mode": "ground", "ground_method": "auto"}'

# Row-crop plots (seed 000): the demo trial, its detected 14 x 8 grid with ids, and the points coloured by plot.
synth wheat-plots --seed 7 --out "$work/wheat.las" --truth "$work/wheat-truth.csv"
"$cli" plots "$work/wheat.las" --count 112 --grid-out "$work/grid.json" --table "$work/plots.csv" > /dev/null 2>&1
project "$work/wheat.cropcloud" "$work/wheat.las" '{"mode": "none"}' '[]' "$work/grid.json"
project "$work/wheat-ground.cropcloud" "$work/wheat.las" "$ground_auto" '[]' "$work/grid.json"
shot demo_wheat_plots "$work/wheat.las"
shot wheat_plots_grid "$work/wheat.las" "$work/wheat.cropcloud"
shot wheat_plots_top --top --colour height "$work/wheat.las" "$work/wheat-ground.cropcloud"

# Orchard trees (seed 002): tree centres and canopy radii as a user places them (here the generator's truth),
# z-ref from three picked ground points in the alleys (the ground is flat at the scene origin's z, 100 m).
synth orchard --seed 2 --out "$work/orchard.las" --truth "$work/orchard-truth.csv"
trees=$(awk -F, 'NR > 1 {printf "%s{\"furrow\": %d, \"centre\": [%s, %s], \"radius_m\": %.3f}", (n++ ? ", " : ""),
                 $1, $3, $4, $6 / 2} END {print ""}' "$work/orchard-truth.csv")
zref=$(awk -F, 'NR > 1 {if ($1 == 1) y1 = $4; else y2 = $4; if (!xmin || $3 < xmin) xmin = $3; if ($3 > xmax) xmax = $3}
  END {ym = (y1 + y2) / 2; printf "{\"mode\": \"points\", \"points\": [[%.3f, %.3f, 100], [%.3f, %.3f, 100], [%.3f, %.3f, 100]]}",
       xmin + 2.5, ym, xmax - 2.5, ym, (xmin + xmax) / 2, y1 - 3}' "$work/orchard-truth.csv")
project "$work/orchard.cropcloud" "$work/orchard.las" "$zref" "[$trees]"
shot orchard_trees_top --top "$work/orchard.las" "$work/orchard.cropcloud"
shot orchard_3d --colour height "$work/orchard.las" "$work/orchard.cropcloud"

# Potted plants (seed 001, the greenhouse floor is a plane), vegetable strips on ridges (seed 003) and maize
# rows (seed 004): heights above the ground model the guide uses for each, in 3D.
synth lettuce-pots --seed 1 --out "$work/lettuce.las"
project "$work/lettuce.cropcloud" "$work/lettuce.las" '{"mode": "ground", "ground_method": "ransac-plane"}' '[]'
shot lettuce_pots_3d --colour height "$work/lettuce.las" "$work/lettuce.cropcloud"
synth cabbage-strip --seed 3 --out "$work/cabbage.las"
project "$work/cabbage.cropcloud" "$work/cabbage.las" '{"mode": "ground", "ground_method": "weighted-sum"}' '[]'
shot cabbage_strip_elevation "$work/cabbage.las"
shot cabbage_strip_height --colour height "$work/cabbage.las" "$work/cabbage.cropcloud"
synth maize-rows --seed 4 --out "$work/maize.las"
project "$work/maize.cropcloud" "$work/maize.las" "$ground_auto" '[]'
shot maize_rows_3d --colour height "$work/maize.las" "$work/maize.cropcloud"
# A close-up: the first 2.5 m of both rows (the scene starts at the default origin, x = 500000).
"$cli" convert "$work/maize.las" "$work/maize-part.las" --crop 500000 4999990 500002.5 5000010 > /dev/null 2>&1
project "$work/maize-part.cropcloud" "$work/maize-part.las" "$ground_auto" '[]'
shot maize_rows_closeup --colour height "$work/maize-part.las" "$work/maize-part.cropcloud"

# Pasture growth (seed 000): the same sward in week 1 and week 6, heights above the local ground model, top view.
for week in 1 6; do
  synth pasture --seed 5 --week "$week" --out "$work/pasture-$week.las"
  project "$work/pasture-$week.cropcloud" "$work/pasture-$week.las" '{"mode": "ground", "ground_method": "local"}' '[]'
  shot "pasture_week$week" --top --colour height "$work/pasture-$week.las" "$work/pasture-$week.cropcloud"
done

# With --check (the docs_screenshots test): every picture the guide or the README shows must come from this script.
if [ -n "$check" ]; then
  missing=0
  for name in $(grep -oh 'screenshots/[A-Za-z0-9_.-]*\.png' "$root"/docs/*.md "$root/README.md" | sort -u); do
    [ -s "$out/${name#screenshots/}" ] || { echo "make_screenshots: $name is shown but not made here" >&2; missing=1; }
  done
  exit "$missing"
fi
