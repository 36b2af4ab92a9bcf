#!/bin/sh
# test_package.sh BUILD_DIR SCRATCH [CMAKE CPACK]: CTest package_deb. Makes the .deb from the binaries already
# built, checks its control data, unpacks it with dpkg -x into a scratch root and runs what it installed: the CLI
# on a synthetic scene, the GUI's --help, the man page against the CLI's subcommands, desktop-file-validate and
# appstreamcli validate. Exit 77 (CTest skip) when the Debian tools are missing.
set -eu
build=$(cd "$1" && pwd) scratch=$2 cmake=${3:-cmake} cpack=${4:-cpack}
fail() { echo "package_deb: FAIL: $*" >&2; exit 1; }
for tool in dpkg-deb dpkg-shlibdeps; do
  command -v "$tool" >/dev/null || { echo "package_deb: $tool not installed (dpkg-dev): skipped"; exit 77; }
done
for tool in desktop-file-validate appstreamcli; do
  command -v "$tool" >/dev/null || fail "$tool not installed: run scripts/setup.sh (scripts/packages.txt lists it)"
done
rm -rf "$scratch"
mkdir -p "$scratch"
start=$(date +%s)

# Packages the tree as built (packaging_files is part of ALL). Building here would relink binaries that the
# tests running beside this one (ctest -j) are executing.
[ -x "$build/bin/cropcloud-cli" ] || fail "build the tree first: $build/bin/cropcloud-cli is missing"
(cd "$build" && "$cpack" -G DEB -B "$scratch/pkg" -D CPACK_INSTALL_CMAKE_PROJECTS= \
   -D CPACK_INSTALL_SCRIPTS="$build/packaging/cpack_prebuilt.cmake") > "$scratch/cpack.log" 2>&1 \
  || { cat "$scratch/cpack.log"; fail "cpack"; }
deb=$(ls "$scratch"/pkg/cropcloud_*.deb)
echo "package_deb: $(basename "$deb") in $(( $(date +%s) - start )) s"

# Control data: runtime libraries from dpkg-shlibdeps, never a -dev package.
depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
for lib in libc6 libstdc++6 libqt5widgets5 libvtk9.1 libpcl-common1.13; do
  echo "$depends" | grep -q "$lib" || fail "Depends lacks $lib"
done
echo "$depends" | grep -q -- '-dev' && fail "Depends names a -dev package"
[ "$(dpkg-deb -f "$deb" Package)" = cropcloud ] || fail "package name"

root="$scratch/root"
dpkg -x "$deb" "$root"
for f in usr/bin/cropcloud-cli usr/bin/cropcloud usr/share/applications/org.cropcloud.cropcloud.desktop \
         usr/share/metainfo/org.cropcloud.cropcloud.metainfo.xml usr/share/mime/packages/cropcloud.xml \
         usr/share/icons/hicolor/scalable/apps/cropcloud.svg usr/share/man/man1/cropcloud-cli.1.gz \
         usr/share/man/man1/cropcloud.1.gz usr/share/doc/cropcloud/copyright usr/share/doc/cropcloud/changelog.gz \
         usr/share/doc/cropcloud/index.md; do
  [ -s "$root/$f" ] || fail "the package does not install /$f"
done
for f in "$root"/usr/bin/*; do
  readelf -d "$f" | grep -q -E 'RPATH|RUNPATH' && fail "$f carries an RPATH"
  readelf -S "$f" | grep -q '\.symtab' && fail "$f is not stripped"
done

# The installed CLI on a small synthetic trial: 3 x 4 plots.
cli="$root/usr/bin/cropcloud-cli"
[ "$("$cli" --version)" = "cropcloud-cli $(dpkg-deb -f "$deb" Version)" ] || fail "--version: $("$cli" --version)"
"$cli" synth wheat-plots --rows 3 --cols 4 --points 40000 --out "$scratch/trial.las" --truth "$scratch/truth.csv"
"$cli" info "$scratch/trial.las" --json > "$scratch/info.json"
grep -q '"points": [1-9]' "$scratch/info.json" || fail "info --json: $(cat "$scratch/info.json")"
"$cli" plots "$scratch/trial.las" --count 12 --grid-out "$scratch/grid.json" --table "$scratch/plots.csv"
[ "$(wc -l < "$scratch/plots.csv")" -eq 13 ] || fail "plots: expected 12 rows, got $(cat "$scratch/plots.csv")"
QT_QPA_PLATFORM=offscreen "$root/usr/bin/cropcloud" --help > "$scratch/gui-help.txt" 2>&1 \
  || { cat "$scratch/gui-help.txt"; fail "cropcloud --help"; }

if [ -n "${DISPLAY:-}" ]; then
  XDG_CONFIG_HOME="$scratch/config" "$root/usr/bin/cropcloud" --screenshot "$scratch/shot.png" --top \
    "$scratch/trial.las" 2> "$scratch/shot.log" || { cat "$scratch/shot.log"; fail "cropcloud --screenshot"; }
  [ "$(wc -c < "$scratch/shot.png")" -gt 20000 ] || fail "the installed cropcloud rendered an empty picture"
fi

# The man page holds a section for every subcommand the installed CLI has.
gzip -dc "$root/usr/share/man/man1/cropcloud-cli.1.gz" > "$scratch/cropcloud-cli.1"
subs=$("$cli" --help | awk '/^Subcommands:/ {on = 1; next} on && /^  [a-z]/ {print $1} on && /^[^ ]/ {on = 0}')
for s in $subs; do
  grep -q "^\.SS $s\$" "$scratch/cropcloud-cli.1" || fail "the man page lacks the subcommand $s"
done

desktop-file-validate "$root/usr/share/applications/org.cropcloud.cropcloud.desktop" || fail "desktop-file-validate"
appstreamcli validate --no-net "$root/usr/share/metainfo/org.cropcloud.cropcloud.metainfo.xml" \
  || fail "appstreamcli validate"
if command -v update-mime-database >/dev/null; then
  cp -r "$root/usr/share/mime" "$scratch/mime"
  update-mime-database "$scratch/mime" || fail "update-mime-database rejects cropcloud.xml"
  grep -q 'application/x-cropcloud-project:\*\.cropcloud' "$scratch/mime/globs2" || fail "no glob for .cropcloud"
fi
echo "package_deb: ok in $(( $(date +%s) - start )) s"
