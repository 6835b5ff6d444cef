# Closed forms over a recording of 5 identical kPa frames at --rate 2 Hz
# (T = 2 s): 9 cells of 5 kPa in a 4 x 5 grid of 2 cm cells, the rest 0.
#  - pressure-time integral of the mean: p_mean T = (9 x 5000 / 20) x 2 =
#    4500 Pa s; of the peak: 5000 x 2 = 10000 Pa s (trapezoid rule, exact
#    for a constant); 0 at the first frame, p (t - t0) on the way;
#  - contact area above 0 (area_meas_m2) = loaded cells x cell area =
#    9 x 4e-4 = 3.6e-3 m2; above 5 and 30 mmHg (0.67, 4.0 kPa) the same;
#    above 70 mmHg (9.33 kPa) 0;
#  - the centre of pressure never moves: its path is 0;
#  - the measured region shares sum to 1 (identity).
fail() { echo "FAIL: $*"; exit 1; }
for f in 1 2 3 4 5; do
    printf '0,5,5,5,0\n0,5,5,5,0\n0,5,5,5,0\n0,0,0,0,0\n\n'
done > const.csv
seat-compare --sensor const.csv --pitch 0.02 --units kPa --v0 0 --roi 0:0.5 \
    --rate 2 --summary -i "$CASE_DIR/lumbar.csv" > out.csv 2> err || fail "exit $?"
awk -F, 'function abs(x) {return x < 0 ? -x : x}
    function near(a, b) {return abs(a - b) <= 1e-9 * (abs(b) > 1 ? abs(b) : 1)}
    /^#metric/{for(i=2;i<=NF;i++)c[$i]=i}
    /^#summary/{for(i=2;i<=NF;i++)s[$i]=i}
    /^metric/{n++; t = $c["time_s"]
      if (!near($c["pti_mean_meas_Pa_s"], 2250 * t)) {print "pti_mean at", t, $c["pti_mean_meas_Pa_s"]; bad++}
      if (!near($c["pti_peak_meas_Pa_s"], 5000 * t)) {print "pti_peak at", t, $c["pti_peak_meas_Pa_s"]; bad++}
      if (!near($c["area_meas_m2"], 9 * 0.0004)) {print "area", $c["area_meas_m2"]; bad++}
      if (!near($c["area_meas_5mmHg_m2"], 0.0036) || !near($c["area_meas_30mmHg_m2"], 0.0036) || $c["area_meas_70mmHg_m2"] != 0) {print "thresholds"; bad++}
      if ($c["cop_path_meas_m"] != 0) {print "path", $c["cop_path_meas_m"]; bad++}
      sh = $c["share_lower_right_meas"] + $c["share_lower_left_meas"] + $c["share_upper_right_meas"] + $c["share_upper_left_meas"]
      if (!near(sh, 1)) {print "shares sum to", sh; bad++}}
    /^summary/{m++
      if (!near($s["pti_mean_meas_Pa_s"], 4500) || !near($s["pti_peak_meas_Pa_s"], 10000)) {print "summary pti", $s["pti_mean_meas_Pa_s"], $s["pti_peak_meas_Pa_s"]; bad++}
      if ($s["time1_s"] - $s["time0_s"] != 2) {print "T", $s["time1_s"]; bad++}}
    END{if (n != 10 || m != 2) {print n " metrics, " m " summaries"; exit 1} exit bad > 0}' out.csv || fail "closed forms"
exit 0
