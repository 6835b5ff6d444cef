# Issue 18 item 4: seat-compare --show with a frame holding 1e9, -1e9 (the
# reader's limits; 1e308 is refused),
# a constant and an all-zero frame: no crash, and the measured map's shades
# follow from the definition (compare_show.c, see frames/extreme-values.t).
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
printf '1,2\n3,1e9\n' > huge.csv
show huge.csv '::' ':@'
# (a negative reading is refused unless --allow-negative: negative.t)
printf '1,2\n3,-1e9\n' > negative.csv
opts=--allow-negative
show negative.csv '=#' '@.'
opts=
printf '5,5\n5,5\n' > constant.csv
show constant.csv '@@' '@@'
printf '0,0\n0,0\n' > zero.csv
show zero.csv '..' '..'
# Beyond a reader's physical range (|cell| <= 1e9 in the file's units) a
# cell is refused with its place, never drawn or summed.
printf '1,2\n3,1e308\n' > beyond.csv
seat-compare --pitch 0.01 --show stream.csv --sensor beyond.csv >out 2>err; st=$?
[ $st -eq 65 ] || { echo "beyond.csv: exit $st, want 65"; fail=1; }
grep -q 'beyond.csv:.*cell 1e+308 is outside' err || { echo "beyond.csv: message"; cat err; fail=1; }
exit $fail
