# Issue 18 item 4: the largest cells a reader accepts (+-1e9), and beyond, a constant and an all-zero
# frame are shown without a crash.  The shades follow from the definition
# (compare_show.c): a cell's shade is ":-=+*#%@"[floor(7.999 * x / peak)],
# '.' for x <= 0, so 1, 2, 3 against a peak of 1e9 are all ':' and the
# peak is '@'; against a peak of 3 they are '=' (2.67), '#' (5.33), '@'.
fail=0
opts=
show() { # FILE EXPECTED-MAP-LINES...
    f=$1; shift
    seat-frames --ascii --pitch 0.01 $opts "$f" >out 2>err; st=$?
    [ $st -eq 0 ] || { echo "$f: exit $st"; cat err; fail=1; return; }
    got=$(sed -n '3,4p' out)
    want=$(printf '%s\n' "$@")
    [ "$got" = "$want" ] || { echo "$f: map"; echo "$got"; echo "want"; echo "$want"; fail=1; }
}
printf '1,2\n3,1e9\n' > huge.csv
show huge.csv '::' ':@'
grep -q 'peak 1e+09 raw' out || { echo "huge.csv: peak line"; cat out; fail=1; }
# (a negative reading is refused unless --allow-negative: negative.t)
printf '1,2\n3,-1e9\n' > negative.csv
opts=--allow-negative
show negative.csv '=#' '@.'
opts=
printf '5,5\n5,5\n' > constant.csv
show constant.csv '@@' '@@'
printf '0,0\n0,0\n' > zero.csv
show zero.csv '..' '..'
printf '1e9,1e9\n1e9,1e9\n' > allhuge.csv
show allhuge.csv '@@' '@@'
# Beyond a reader's physical range (|cell| <= 1e9 in the file's units) a
# cell is refused with its place, never drawn or summed.
printf '1,2\n3,1e308\n' > beyond.csv
seat-frames --ascii --pitch 0.01 beyond.csv >out 2>err; st=$?
[ $st -eq 65 ] || { echo "beyond.csv: exit $st, want 65"; fail=1; }
grep -q 'beyond.csv:.*cell 1e+308 is outside' err || { echo "beyond.csv: message"; cat err; fail=1; }
exit $fail
