# make run's Fig. 8 comparison (seat-pipeline paper, the Sensomative
# recording, region v 0.08:0.2) rests on the sensors of the backrest layout
# whose centre lies in that band -- counted here from the layout file: 6,
# fewer than 8 -- so the job warns under its "left share simulated" line,
# naming that count, and says the recording is in raw counts.
fail() { echo "FAIL: $*"; exit 1; }
L="$SEAT_DATASETS/sensors/sensomative-backrest.csv"
n=$(awk -F, '!/^#/ && $1 != "sensor" && $4 >= 0.08 && $4 < 0.2 {n++} END{print n}' "$L")
[ "$n" = 6 ] || fail "the layout has $n sensors in the lumbar band, not 6"
seat-pipeline paper --datasets "$SEAT_DATASETS" -o p.h5 --figures figs > out.txt 2> err.txt ||
    { cat err.txt; fail "paper exited $?"; }
grep -q 'left share simulated' out.txt || fail "no left share line"
grep -q "warning: Fig. 8 comparison: few_cells;.*raw_counts ($n cells in the region" err.txt ||
    { cat err.txt; fail "no warning naming $n cells"; }
exit 0
