# A whole recording is a time series: seat-compare over every frame of the
# Sensomative recording user3_s1.csv gives one metric record per frame and
# case, counted against the file itself (its lines less the incomplete
# first one the reader skips and says so), frame numbers 1..N in order,
# time_s = (frame - 1) / 10 from --rate 10 (the file has no time column;
# its README states 10 Hz), and the label of each frame is field 32 of its
# line (the circuit).  Without --rate, time_s is empty (the file does not
# know it).
W="$SEAT_DATASETS/recordings/sensomative_wheelchair/data/csv_files/user3_s1.csv"
L="$SEAT_DATASETS/sensors/sensomative-backrest.csv"
fail() { echo "FAIL: $*"; exit 1; }
[ -r "$W" ] || fail "no $W"
seat-compare --sensor "$W" --layout "$L" --label-field 32 --rate 10 \
    -i "$CASE_DIR/lumbar.csv" > out.csv 2> err || fail "exit $?"
skipped=$(sed -n 's/^## seat-compare: skipped \([0-9]*\) line.*/\1/p' out.csv)
[ -n "$skipped" ] || skipped=0
lines=$(wc -l < "$W")
want=$((lines - skipped))
tail -n +$((skipped + 1)) "$W" | tr -d '\r' | cut -d, -f32 > labels
for c in even tilted; do
    awk -F, -v c=$c '/^#metric/{for(i=2;i<=NF;i++)k[$i]=i}
        $1 == "metric" && $2 == c {print $k["frame"] "," $k["time_s"] "," $k["label"]}' out.csv > got
    [ "$(wc -l < got)" -eq "$want" ] || fail "$c: $(wc -l < got) metric records, the file has $want frames"
    paste -d, got labels | awk -F, '
        function abs(x) {return x < 0 ? -x : x}
        {n++; if ($1 != n) {print "record " n ": frame " $1; bad++}
         if (abs($2 - (n - 1) / 10) > 1e-9) {print "frame " n ": time_s " $2; bad++}
         if ($3 != $4) {print "frame " n ": label " $3 ", line says " $4; bad++}}
        END{exit bad > 0}' || fail "$c: frames, times or labels"
done
# no --rate: no time
seat-compare --sensor "$W" --layout "$L" --frames 1:3 -i "$CASE_DIR/lumbar.csv" 2>/dev/null |
    awk -F, '/^#metric/{for(i=2;i<=NF;i++)k[$i]=i} /^metric/{n++; if ($k["time_s"] != "") bad++}
        END{exit (n != 6 || bad)}' || fail "time_s without --rate"
exit 0
