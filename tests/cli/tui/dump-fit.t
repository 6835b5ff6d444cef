# --dump: seat-fit's lean for the frame shown sits beside the model's tilt
# (--fit FILE), read from the fit record of that frame; a frame the file
# does not fit says so; a posture that touches nothing gets a sentence in
# the map instead of a blank one; a --fit file without fit records is
# refused (65) and a missing one is 66.
fail() { echo "FAIL: $*"; cat out 2>/dev/null; exit 1; }
W="$SEAT_DATASETS/recordings/sensomative_wheelchair/data/csv_files"
L="$TOP/datasets/sensors/sensomative-backrest.csv"
seat-fit --sensor "$W/user3_s1.csv" --layout "$L" --frames 1:20 -o fit.csv ||
    fail "seat-fit"
want=$(awk -F, '/^#fit/ {for (i = 2; i <= NF; i++) c[$i] = i}
    $1 == "fit" && $c["frame"] == 12 {printf "%.2f", $c["tilt"]}' fit.csv)
[ -n "$want" ] || fail "no fit of frame 12"
seat-tui --dump --size 110x48 --sensor "$W/user3_s1.csv" --frame 12 --tilt 0.35 \
    --fit fit.csv > out || fail "dump status $?"
grep -q 'seat-fit, this frame' out || fail "no seat-fit section"
grep -Eq "tilt fit $want\|? +model 0\.35" out || fail "not 'tilt fit $want ... model 0.35'"
seat-tui --dump --size 110x48 --sensor "$W/user3_s1.csv" --frame 30 --fit fit.csv > out ||
    fail "dump status $?"
grep -q 'no fit of frame 30' out || fail "frame 30 has no fit and should say so"

seat-tui --dump --posture slouched > out || fail "dump status $?"
grep -q 'Nothing touches the backrest: the slouched' out || fail "no sentence for an empty map"

printf '## not a fit\n#case,id\ncase,x\n' > nofit.csv
seat-tui --dump --fit nofit.csv > out 2> err; st=$?
[ $st = 65 ] || fail "no fit records: status $st"
grep -q 'nofit.csv: no fit record' err || fail "message: $(cat err)"
seat-tui --dump --fit no-such.csv > out 2> err; st=$?
[ $st = 66 ] || fail "missing --fit file: status $st"
exit 0
