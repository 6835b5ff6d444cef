# Issue 18 item 4: one huge, one hugely negative, a constant and an all-zero
# frame are shown without a crash.  The shades follow from the definition
# (compare_show.c): a cell's shade is ":-=+*#%@"[floor(7.999 * x / peak)],
# '.' for x <= 0, so 1, 2, 3 against a peak of 1e308 are all ':' and the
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
printf '1,2\n3,1e308\n' > huge.csv
show huge.csv '::' ':@'
grep -q 'peak 1e+308 raw' out || { echo "huge.csv: peak line"; cat out; fail=1; }
# (a negative reading is refused unless --allow-negative: negative.t)
printf '1,2\n3,-1e308\n' > negative.csv
opts=--allow-negative
show negative.csv '=#' '@.'
opts=
printf '5,5\n5,5\n' > constant.csv
show constant.csv '@@' '@@'
printf '0,0\n0,0\n' > zero.csv
show zero.csv '..' '..'
printf '1e308,1e308\n1e308,1e308\n' > allhuge.csv
show allhuge.csv '@@' '@@'
exit $fail
