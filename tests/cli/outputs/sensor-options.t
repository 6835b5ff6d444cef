# One sensor-option set (stages/cli/cli_sensor.h): every program that reads
# a recording takes the same options and refuses the same bad values with
# the same message (the program's name aside) and status 64, nothing on
# stdout.  The programs are those whose --help offers --pitch (so a new one
# cannot slip past), and seat-map for --roi, whose syntax is the same
# V0:V1[,U0:U1].  The messages are written out here, as README.md and the
# --help texts state the ranges; the layout names are the files of
# datasets/sensors.
fail() { echo "FAIL: $*"; exit 1; }
bindir=$(dirname "$(command -v seat-segment)")
progs=
for p in $(cd "$bindir" && ls seat-* | sort); do
    "$bindir/$p" --help | grep -q -- '--pitch' && progs="$progs $p"
done
[ "$progs" = " seat-compare seat-fit seat-frames seat-pipeline seat-tui" ] ||
    fail "the programs with the sensor options are '$progs'"
names=$(cd "$SEAT_DATASETS/sensors" && ls *.csv | grep -v -- '-place' |
        sed 's/\.csv$//' | sort | awk '{ printf "%s%s", (NR > 1 ? ", " : ""), $0 }')
roi="is not V0:V1 or V0:V1,U0:U1 (metres, V0 < V1, U0 < U1)"
# option | value | message
table="--roi|0.2:0.1|--roi: '0.2:0.1' $roi
--roi|0.1|--roi: '0.1' $roi
--roi|0:0.5,0.1:-0.1|--roi: '0:0.5,0.1:-0.1' $roi
--roi|0:0.5x|--roi: '0:0.5x' $roi
--roi|-0.1,0.1,0.08,0.2|--roi: '-0.1,0.1,0.08,0.2' $roi
--pitch|0|--pitch: '0' is not DU_M or DU_M:DV_M, metres from 1e-6 to 10
--pitch|11|--pitch: '11' is not DU_M or DU_M:DV_M, metres from 1e-6 to 10
--pitch|0.01:x|--pitch: '0.01:x' is not DU_M or DU_M:DV_M, metres from 1e-6 to 10
--units|bogus|--units: 'bogus' is not raw, Pa, kPa or mmHg
--format|bogus|--format: 'bogus' is not tekscan, xsensor, discrete, matrix, json, pliance or auto
--layout|no-such-mat|--layout: 'no-such-mat' is neither a file nor a layout name ($names)
--pad|0|--pad: 0 is outside [1, 64]
--pad|65|--pad: 65 is outside [1, 64]
--frames|3:1|--frames: '3:1' is not A or A:B with A <= B
--frames|x|--frames: 'x' is not A or A:B with A <= B
--skip|-1|--skip: '-1' is not a line count
--label-field|0|--label-field: '0' is not a field number from 1
--tare|x|--tare: 'x' is not first, min or a reading from -1e9 to 1e9
--up|sideways|--up: 'sideways' is not top, bottom, left or right
--u0|11|--u0: 11 is outside [-10, 10]
--v0|-11|--v0: -11 is outside [-10, 10]
--calibration|0|--calibration: 0 is outside [1e-12, 1e+12]"
check() { # PROGRAM OPTION VALUE MESSAGE
    "$bindir/$1" --sensor rec.csv "$2" "$3" < /dev/null > out 2> err; st=$?
    [ $st = 64 ] || fail "$1 $2 $3: status $st, want 64"
    [ -s out ] && fail "$1 $2 $3: wrote to stdout"
    printf '%s: %s (see --help)\n' "$1" "$4" > want
    cmp -s want err || { diff want err; fail "$1 $2 $3: stderr"; }
}
printf '%s\n' "$table" | while IFS='|' read -r opt val msg; do
    for p in $progs; do
        check "$p" "$opt" "$val" "$msg"
    done
    if [ "$opt" = --roi ]; then
        "$bindir/seat-map" --roi "$val" < /dev/null > out 2> err; st=$?
        [ $st = 64 ] || fail "seat-map --roi $val: status $st, want 64"
        printf 'seat-map: %s (see --help)\n' "$msg" > want
        cmp -s want err || { diff want err; fail "seat-map --roi $val: stderr"; }
    fi
done || exit 1
# and a layout by name is the file of that name in datasets/sensors
"$bindir/seat-frames" --layout sensomative-backrest \
    "$SEAT_DATASETS/recordings/sensomative_wheelchair/data/csv_files/user1_s1.csv" \
    --frames 1 > byname.csv || fail "--layout sensomative-backrest: exit $?"
"$bindir/seat-frames" --layout "$SEAT_DATASETS/sensors/sensomative-backrest.csv" \
    "$SEAT_DATASETS/recordings/sensomative_wheelchair/data/csv_files/user1_s1.csv" \
    --frames 1 > bypath.csv || fail "--layout PATH: exit $?"
grep -v '^##' byname.csv > a; grep -v '^##' bypath.csv > b
[ -s a ] && cmp -s a b || fail "--layout NAME and --layout PATH read differently"
exit 0
