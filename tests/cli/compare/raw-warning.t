# seat-compare says when the mat's numbers cannot mean much: raw counts
# with no --calibration (no figure in Pa), and a resting offset (every cell
# of frame 1 above zero: the PoPu Sensomatt sheet reads 475 counts or more
# in every cell, its smallest in frame 1, as python's json module finds).
# --tare takes the offset off and its warning goes; a kPa file warns of
# nothing.
seat-segment | seat-forces | seat-contact > stream.csv || exit 1
f="$SEAT_DATASETS/recordings/popu_bed/preview_data/sensomatt_data/4/supine1_0.json"
[ -r "$f" ] || { echo "no $f"; exit 1; }
low=$(python3 -c 'import json, sys
print(min(json.load(open(sys.argv[1]))["snapshots"]["0"]["sensomatt_readings"]))' "$f") || exit 1
fail=0
seat-compare --sensor "$f" --pitch 0.05 --frames 1 stream.csv > /dev/null 2> err || { cat err; exit 1; }
grep -q "^seat-compare: warning: .*supine1_0.json holds raw counts and no --calibration" err || { echo "no raw warning"; cat err; fail=1; }
grep -q "every cell of its frame 1 reads at least $low counts: a resting offset" err || { echo "no offset warning ($low)"; cat err; fail=1; }
seat-compare --sensor "$f" --pitch 0.05 --tare min --calibration 100 --frames 1 stream.csv > /dev/null 2> err || { cat err; exit 1; }
[ -s err ] && { echo "warned with --tare and --calibration:"; cat err; fail=1; }
printf '1,2\n3,4\n' > kpa.csv
seat-compare --sensor kpa.csv --pitch 0.05 --units kPa stream.csv > /dev/null 2> err || { cat err; exit 1; }
# (a 2 x 2 mat may well be warned about for its few cells, not for counts)
grep -q 'raw' err && { echo "warned of raw counts on a kPa file:"; cat err; fail=1; }
exit $fail
