# Many recordings in one run, one summary row each: two Sensomative
# recordings (one by --sensor, one by --sensor-list) against the two cases
# of lumbar.csv give 4 summary records, and each equals the aggregate of
# its own metric records computed here independently (python): the frame
# count and range, the means of r, gain, left and upper shares and region
# shares (over the frames where they are defined), the largest peak, the
# path of the centre of pressure (the sum of the steps between consecutive
# centres), and the frames with a warning.
W="$SEAT_DATASETS/recordings/sensomative_wheelchair/data/csv_files"
L="$SEAT_DATASETS/sensors/sensomative-backrest.csv"
fail() { echo "FAIL: $*"; exit 1; }
[ -r "$W/user1_s1.csv" ] || fail "no $W"
printf '# the second recording\n%s\n' "$W/user3_s1.csv" > list
seat-compare --sensor "$W/user1_s1.csv" --sensor-list list --layout "$L" \
    --label-field 32 --rate 10 --summary -i "$CASE_DIR/lumbar.csv" > out.csv 2> err || fail "exit $?"
[ "$(grep -c 'warning: case' err)" = 4 ] || { cat err; fail "one warning line per case and recording"; }
python3 - out.csv <<'PY' || fail "summary differs from its metric records"
import csv, math, sys
head, metric, summary = {}, {}, []
for row in csv.reader(open(sys.argv[1])):
    if not row or row[0].startswith("##"):
        continue
    if row[0].startswith("#"):
        head[row[0][1:]] = row[1:]
        continue
    rec = dict(zip(head[row[0]], row[1:]))
    if row[0] == "metric":
        metric.setdefault((rec["case"], rec["sensor"], rec["pad"]), []).append(rec)
    elif row[0] == "summary":
        summary.append(rec)
def num(x):
    return float(x) if x != "" else math.nan
def close(a, b):
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    return abs(a - b) <= 1e-9 * max(1.0, abs(a), abs(b))
bad = 0
if len(summary) != 4 or len(metric) != 4:
    print(len(summary), "summaries,", len(metric), "series; want 4"); sys.exit(1)
for s in summary:
    rows = metric[(s["case"], s["sensor"], s["pad"])]
    want = {"frames": len(rows), "first_frame": num(rows[0]["frame"]),
            "last_frame": num(rows[-1]["frame"]),
            "time0_s": num(rows[0]["time_s"]), "time1_s": num(rows[-1]["time_s"]),
            "max_peak_meas_raw": max(num(r["peak_meas_raw"]) for r in rows),
            "warned_frames": sum(1 for r in rows if r["warning"])}
    for col in ["r", "gain_raw_per_Pa", "nrmse", "left_sim", "left_meas", "upper_sim",
                "upper_meas", "cop_u_meas_m", "cop_v_meas_m", "cop_offset_m",
                "share_lower_right_meas", "share_lower_left_meas",
                "share_upper_right_meas", "share_upper_left_meas",
                "share_upper_left_sim", "mean_meas_raw"]:
        xs = [num(r[col]) for r in rows if r[col] != ""]
        want["mean_" + col] = sum(xs) / len(xs) if xs else math.nan
    path, prev = 0.0, None
    for r in rows:
        if r["cop_u_meas_m"] == "":
            continue
        c = (num(r["cop_u_meas_m"]), num(r["cop_v_meas_m"]))
        if prev:
            path += math.hypot(c[0] - prev[0], c[1] - prev[1])
        prev = c
    want["cop_path_meas_m"] = path
    for k, v in want.items():
        if not close(num(s[k]), float(v)):
            print(s["case"], s["sensor"], k, s[k], "want", v); bad += 1
    print(s["case"], s["sensor"].split("/")[-1], "frames", s["frames"], "mean r", s["mean_r"])
sys.exit(bad > 0)
PY
exit 0
