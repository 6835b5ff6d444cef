# --png writes a PNG (gnuplot, pngcairo) of the selected cases side by side,
# renamed into place; a failing gnuplot leaves no file behind.
command -v gnuplot >/dev/null || { echo "no gnuplot"; exit 77; }
set -e
seat-map --png two.png --roi 0.08:0.2,-0.1:0.1 --title "two cases" \
    -i "$TOP/tests/cli/map/ellipses.csv"
[ -s two.png ]
# the 8-byte PNG signature
[ "$(od -An -tx1 -N8 two.png | tr -d ' \n')" = 89504e470d0a1a0a ]
ls -A | grep -v '^two.png$' && { echo "temporary files left"; exit 1; }
# a directory that does not exist: cannot create, nothing left
set +e
seat-map --png no/such/dir/x.png -i "$TOP/tests/cli/map/ellipses.csv" 2>err
st=$?
set -e
[ $st -eq 73 ] || { echo "status $st"; cat err; exit 1; }
grep -q 'cannot create' err
