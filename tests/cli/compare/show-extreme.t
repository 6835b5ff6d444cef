# Issue 18 item 4: seat-compare --show with a frame holding 1e9, -1e9 (the
# reader's limits; 1e308 is refused),
# a constant and an all-zero frame: no crash, and the measured map's shades
# follow from the definition (compare_show.c, see frames/extreme-values.t).
# the frames and their shades: tests/tools/extreme.inc
. "$TOP/tests/tools/extreme.inc"
seat-segment | seat-forces | seat-contact > stream.csv || exit 1
fail=0
opts=
show() { # FILE EXPECTED-MEASURED-ROWS...
    f=$1; shift
    seat-compare --sensor "$f" --pitch 0.01 $opts --show stream.csv >out 2>err; st=$?
    [ $st -eq 0 ] || { echo "$f: exit $st"; cat err; fail=1; return; }
    got=$(grep -v '^seat-compare: warning' err | sed -n '4,5p' | awk '{print $2}')
    want=$(printf '|%s|\n' "$@")
    [ "$got" = "$want" ] || { echo "$f: measured map"; cat err; echo "want"; echo "$want"; fail=1; }
}
extreme_frames
refused_beyond seat-compare --pitch 0.01 --show stream.csv --sensor
exit $fail
