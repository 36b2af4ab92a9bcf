#!/bin/sh
# make_manpage.sh CLI OUT VERSION: writes the cropcloud-cli(1) man page from the binary's own --help, so every
# subcommand (including ones added later) and every option appears exactly as the program accepts it.
set -eu
cli=$1 out=$2 version=$3

# roff: escape backslashes, turn '-' into the minus sign \- (so options copy-paste), protect lines starting with
# a dot or an apostrophe (control characters at the start of a roff line).
esc() { sed -e 's/\\/\\e/g' -e 's/-/\\-/g' -e "s/^\\([.']\\)/\\\\\\&\\1/"; }

subs=$("$cli" --help | awk '/^Subcommands:/ {on = 1; next} on && /^  [a-z]/ {print $1} on && /^[^ ]/ {on = 0}')
[ -n "$subs" ] || { echo "make_manpage.sh: no subcommands in '$cli --help'" >&2; exit 1; }

tmp="$out.tmp.$$"
trap 'rm -f "$tmp"' EXIT
{
  printf '.TH CROPCLOUD\\-CLI 1 "" "cropcloud %s" "User Commands"\n' "$version"
  printf '.SH NAME\ncropcloud\\-cli \\- LiDAR maps of fields, plots and trees, headless\n'
  printf '.SH SYNOPSIS\n.B cropcloud\\-cli\n.I SUBCOMMAND\n[\\fIOPTIONS\\fR] \\fIARGS\\fR...\n.br\n'
  printf '.B cropcloud\\-cli\n.I SUBCOMMAND\n.B \\-\\-help\n'
  printf '.SH DESCRIPTION\n'
  printf 'The batch side of the cropcloud desktop application: the same analysis core (ground models, plot grids,\n'
  printf 'tree and plant measurements, percentile heights, validation against hand measurements) run from the\n'
  printf 'command line. Coordinates in every output are in the map'"'"'s original frame.\n'
  printf 'The user guide is installed in \\fI/usr/share/doc/cropcloud/\\fR.\n'
  printf '.SH SUBCOMMANDS\n'
  for s in $subs; do
    printf '.SS %s\n' "$s"
    # The first line of a subcommand's help is its description; the rest is the usage and the option table.
    "$cli" "$s" --help | sed -e "s|^Usage: [^ ]*|Usage: cropcloud-cli|" > "$tmp.sub"
    head -n 1 "$tmp.sub" | esc
    printf '.PP\n.nf\n'
    tail -n +2 "$tmp.sub" | sed '/^$/d' | esc
    printf '.fi\n'
  done
  rm -f "$tmp.sub"
  printf '.SH EXIT STATUS\n'
  printf '.TP\n0\nSuccess.\n.TP\n1\nUsage error (unknown option, missing argument).\n'
  printf '.TP\n2\nUnreadable or invalid input: one line on standard error names the file and the problem.\n'
  printf '.TP\n3\nProcessing failed (for example no point above the canopy threshold).\n'
  printf '.SH EXAMPLES\n.nf\n'
  printf 'cropcloud\\-cli synth wheat\\-plots \\-\\-out wheat.las \\-\\-truth truth.csv\n'
  printf 'cropcloud\\-cli plots wheat.las \\-\\-count 112 \\-\\-grid\\-out grid.json \\-\\-table plots.csv\n'
  printf 'cropcloud\\-cli evaluate \\-\\-truth truth.csv \\-\\-estimate plots.csv \\-\\-key plot_id \\e\n'
  printf '    \\-\\-truth\\-column height \\-\\-estimate\\-column h_p99\n'
  printf '.fi\n'
  printf '.SH SEE ALSO\n.BR cropcloud (1)\n'
} > "$tmp"
mv "$tmp" "$out"
