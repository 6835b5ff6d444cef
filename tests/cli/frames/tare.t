# --tare on the PoPu Sensomatt sheet (about 486 counts at rest in every
# cell): python3's json module reads the snapshots independently, and
#   --tare first:  frame 1 sums to 0; frame k to the sum over cells of
#                  max(0, x_k - x_1) (a cell below its baseline reads 0);
#   --tare min:    each cell minus its minimum over the 20 frames;
#   --tare 480:    each cell minus 480, clamped at 0.
f="$SEAT_DATASETS/recordings/popu_bed/preview_data/sensomatt_data/4/supine1_0.json"
[ -r "$f" ] || { echo "no $f"; exit 1; }
command -v python3 >/dev/null || { echo "no python3"; exit 77; }
for t in first min 480; do
    seat-frames --pitch 0.05 --tare $t "$f" > $t.csv || { echo "tare $t failed"; exit 1; }
done
python3 - "$f" <<'PY' || exit 1
import json, sys
d = json.load(open(sys.argv[1]))
snaps = [d["snapshots"][k]["sensomatt_readings"]
         for k in sorted(d["snapshots"], key=int)]
base = {"first": snaps[0],
        "min": [min(s[i] for s in snaps) for i in range(len(snaps[0]))],
        "480": [480] * len(snaps[0])}
bad = 0
for t, b in base.items():
    rows = [l.split(",") for l in open(t + ".csv") if not l.startswith("#")]
    head = [l for l in open(t + ".csv") if l.startswith("#frame")][0]
    col = {n: i for i, n in enumerate(head.strip().split(","))}
    if len(rows) != len(snaps):
        print(t, len(rows), "records for", len(snaps), "snapshots"); bad += 1
    for k, (r, s) in enumerate(zip(rows, snaps)):
        want = sum(max(0, x - y) for x, y in zip(s, b))
        if float(r[col["sum"]]) != want:
            print(t, "frame", k + 1, "sum", r[col["sum"]], "want", want); bad += 1
    if t == "first" and float(rows[0][col["sum"]]) != 0:
        print("first: frame 1 does not sum to 0"); bad += 1
sys.exit(bad > 0)
PY
