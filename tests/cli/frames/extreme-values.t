# Issue 18 item 4: the largest cells a reader accepts (+-1e9), and beyond, a constant and an all-zero
# frame are shown without a crash.  The frames and the shades that follow
# from the definition: tests/tools/extreme.inc; against a peak of 3, 1, 2, 3
# are '=' (2.67), '#' (5.33), '@'.
. "$TOP/tests/tools/extreme.inc"
fail=0
opts=
show() { # FILE EXPECTED-MAP-LINES...
    f=$1; shift
    seat-frames --ascii --pitch 0.01 $opts "$f" >out 2>err; st=$?
    [ $st -eq 0 ] || { echo "$f: exit $st"; cat err; fail=1; return; }
    got=$(sed -n '3,4p' out)
    want=$(printf '%s\n' "$@")
    [ "$got" = "$want" ] || { echo "$f: map"; echo "$got"; echo "want"; echo "$want"; fail=1; }
    if [ "$f" = huge.csv ]; then
        grep -q 'peak 1e+09 raw' out || { echo "huge.csv: peak line"; cat out; fail=1; }
    fi
}
extreme_frames
printf '1e9,1e9\n1e9,1e9\n' > allhuge.csv
show allhuge.csv '@@' '@@'
refused_beyond seat-frames --ascii --pitch 0.01
exit $fail
