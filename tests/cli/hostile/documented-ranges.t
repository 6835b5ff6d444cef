# Issue 18 item 11: every option range README.md documents is the range the
# program checks: both documented ends are accepted (no usage error, exit
# not 64) and a value just outside either end is refused with exit 64.
# Each row: the README's range (cited by its table), the command with @ for
# the value, the ends, and one value just outside each end.
seat-segment --recline 135 | seat-forces | seat-contact > stream.csv || exit 1
mat="$TOP/tests/cli/material/foam-test.csv"
fail=0
row() { # LO HI BELOW ABOVE COMMAND-WITH-@...
    lo=$1 hi=$2 below=$3 above=$4; shift 4
    for v in "$lo" "$hi"; do
        cmd=$(printf '%s\n' "$*" | sed "s|@|$v|")
        sh -c "$cmd" </dev/null >/dev/null 2>err; st=$?
        [ $st -ne 64 ] || { echo "documented end refused: $cmd"; cat err; fail=1; }
    done
    for v in "$below" "$above"; do
        cmd=$(printf '%s\n' "$*" | sed "s|@|$v|")
        sh -c "$cmd" </dev/null >/dev/null 2>err; st=$?
        [ $st -eq 64 ] || { echo "outside the documented range, exit $st: $cmd"; fail=1; }
    done
}
# seat-segment: recline 90-180, tilt 0-1, friction 0-2
row 90 180 89.9999 180.0001 seat-segment --recline @
row 0 1 -0.0001 1.0001 seat-segment --tilt @
row 0 2 -0.0001 2.0001 seat-segment --friction @
# seat-contact: --surface-degree 0-6
row 0 6 -1 7 seat-contact --surface-degree @ -i stream.csv
# seat-map: --cols 20-1000
row 20 1000 19 1001 seat-map --ascii --cols @ -i stream.csv
# seat-pipeline: recline 90-180, tilt 0-1, grid-mm 0.2 to 100
row 90 180 89.9999 180.0001 seat-pipeline -n --recline @ -o x.h5
row 0 1 -0.0001 1.0001 seat-pipeline -n --tilt @ -o x.h5
row 0.2 100 0.1999 100.0001 seat-pipeline --no-maps --grid-mm @ -o x.h5
# seat-tui: recline 90-180, tilt 0-1, friction 0-2
row 90 180 89.9999 180.0001 seat-tui --dump --recline @
row 0 1 -0.0001 1.0001 seat-tui --dump --tilt @
row 0 2 -0.0001 2.0001 seat-tui --dump --friction @
# seat-material: --degree 0-8, --strain-degree 1-9, --poisson 0-0.5
row 0 8 -1 9 seat-material --data "$mat" --degree @
row 1 9 0 10 seat-material --data "$mat" --strain-degree @
row 0 0.5 -0.0001 0.5001 seat-material --data "$mat" --poisson @
exit $fail
