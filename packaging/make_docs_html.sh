#!/bin/sh
# make_docs_html.sh CMARK_GFM DOCS_DIR OUT_DIR: the Markdown user guide as self-contained HTML pages (links between
# pages rewritten from .md to .html, screenshots copied), which Help > User guide opens in the desktop's browser.
set -eu
cmark=$1 docs=$2 out=$3
mkdir -p "$out"
# A page or picture the guide links to but that does not exist fails the build, so the guide cannot rot.
broken=0
for md in "$docs"/*.md; do
  for target in $(grep -o '](\([^)#:]*\)' "$md" | sed 's/^](//'); do
    [ -e "$docs/$target" ] || { echo "make_docs_html.sh: $md links to $target, which does not exist" >&2; broken=1; }
  done
done
[ "$broken" -eq 0 ] || exit 1
for md in "$docs"/*.md; do
  name=$(basename "$md" .md)
  title=$(sed -n 's/^# //p' "$md" | head -n 1)
  {
    printf '<!DOCTYPE html>\n<html lang="en">\n<head>\n<meta charset="utf-8">\n'
    printf '<title>%s - cropcloud user guide</title>\n' "$title"
    printf '<style>\n'
    printf 'body{font-family:sans-serif;max-width:60em;margin:2em auto;padding:0 1em;line-height:1.5;color:#1b1b1b}\n'
    printf 'img{max-width:100%%;border:1px solid #ccc}\ncode,pre{background:#f3f3f3;font-size:0.92em}\n'
    printf 'pre{padding:0.6em;overflow-x:auto}\ntable{border-collapse:collapse}\n'
    printf 'td,th{border:1px solid #ccc;padding:0.25em 0.6em;vertical-align:top}\nth{background:#eef3ee}\n'
    printf 'a{color:#1f6f43}\n</style>\n</head>\n<body>\n'
    [ "$name" = index ] || printf '<p><a href="index.html">cropcloud user guide</a></p>\n'
    "$cmark" -e table -e autolink "$md" | sed -e 's/href="\([^":#]*\)\.md\(#[^"]*\)\{0,1\}"/href="\1.html\2"/g'
    printf '</body>\n</html>\n'
  } > "$out/$name.html.tmp"
  mv "$out/$name.html.tmp" "$out/$name.html"
done
if [ -d "$docs/screenshots" ]; then
  mkdir -p "$out/screenshots"
  cp "$docs"/screenshots/*.png "$out/screenshots/"
fi
