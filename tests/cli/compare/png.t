# seat-compare --png draws the four-panel comparison of the first case and
# frame: the file exists and is a whole PNG (signature and IEND), and the
# data it was drawn from (--png-data) holds, cell by cell, recorded (panel
# 1) minus simulated-sampled (panel 3) in panel 4, and panel 1 is the frame
# itself (frame.csv in kPa, drawn in kPa).  --series-png draws the series.
fail() { echo "FAIL: $*"; exit 1; }
seat-compare --sensor "$CASE_DIR/frame.csv" --pitch 0.02 --units kPa --v0 0 \
    --roi 0.08:0.2 --png cmp.png --series-png series.png --png-data gp \
    -i "$CASE_DIR/lumbar.csv" > out.csv || fail "exit $?"
for f in cmp.png series.png; do
    [ -s $f ] || fail "no $f"
    [ "$(head -c 8 $f | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] || fail "$f: not a PNG signature"
    [ "$(tail -c 8 $f | od -An -tx1 | tr -d ' \n')" = 49454e44ae426082 ] || fail "$f: no IEND at the end"
done
for k in 1 2 3 4; do [ -s gp/compare-$k.dat ] || fail "no gp/compare-$k.dat"; done
[ -s gp/series.dat ] || fail "no gp/series.dat"
paste -d' ' gp/compare-1.dat gp/compare-3.dat gp/compare-4.dat | awk '
    function abs(x) {return x < 0 ? -x : x}
    /^#/{next}
    {n++; d = $5 - $10; if (abs($15 - d) > 1e-5 * (abs(d) > 1 ? abs(d) : 1)) {print "cell " n ": " $15 " != " $5 " - " $10; bad++}
     if ($1 != $6 || $1 != $11 || $2 != $7) {print "cell " n " not at the same place"; bad++}}
    END{if (n != 120) {print n " cells, want 120"; exit 1} exit bad > 0}' || fail "difference panel"
# panel 1 is the frame: the sum of its values equals the sum of frame 1 (kPa)
want=$(sed -n '1,10p' "$CASE_DIR/frame.csv" | tr ',' '\n' | awk '{s+=$1} END{printf "%.4f", s}')
got=$(awk '!/^#/{s+=$5} END{printf "%.4f", s}' gp/compare-1.dat)
[ "$want" = "$got" ] || fail "panel 1 sums to $got, frame 1 to $want"
# a bad place for the figure: exit 73, nothing left there
seat-compare --sensor "$CASE_DIR/frame.csv" --pitch 0.02 --v0 0 --png nodir/x.png \
    -i "$CASE_DIR/lumbar.csv" > /dev/null 2> err; st=$?
[ $st = 73 ] || { cat err; fail "--png nodir/x.png: exit $st, want 73"; }
exit 0
