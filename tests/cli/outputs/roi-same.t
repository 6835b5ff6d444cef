# One --roi V0:V1[,U0:U1] means one rectangle in seat-map and seat-compare
# (stages/cli/cli_sensor.h): v first, then u; a cell is in it when its
# centre is.  Independent figures:
#  - one eq 25 ellipse at u = 0, v = 0.14 m (a 0.04, b 0.02 m, p0 10 kPa:
#    F = (2/3) pi a b p0 = 16.7552 N) lies inside 0.08:0.2,-0.1:0.1, so the
#    load there is F (integral of P dA = F), and 0.14:0.2 cuts it through
#    its centre, so the load there is F / 2 = 8.3776 N (symmetry);
#  - on 2 cm cells from u = -0.22, v = 0 (22 x 25 of them): 0.08:0.2 holds
#    the 6 rows with centres 0.09 ... 0.19, and -0.1:0.1 the 10 columns with
#    centres -0.09 ... 0.09: 60 cells; 0.14:0.2 holds 3 rows x 22 = 66;
#    0.14:0.2,-0.1:0.1 3 x 10 = 30;
#  - a recording of 1 kPa in every 2 cm cell: the measured load in the ROI
#    is cells x 1000 Pa x 4e-4 m2 (60: 24 N, 66: 26.4 N, 30: 12 N).
fail() { echo "FAIL: $*"; exit 1; }
cat > el.csv <<'END'
#case,id,posture,recline_deg,tilt,seat
case,k1,normal,135,0.5,economy
#ellipse,case,seg,side,u_m,v_m,theta_deg,F_N,A_per_m,B_per_m,k,a_m,b_m,p0_Pa
ellipse,k1,5,L,0,0.14,90,16.755160819145562,1.5,3.5,0.5,0.04,0.02,10000
END
awk 'BEGIN { for (r = 0; r < 25; r++) { s = ""
        for (c = 0; c < 22; c++) s = s (c ? "," : "") 1
        print s } }' > mat.csv
G="--du-m 0.02 --dv-m 0.02 --u0-m -0.22 --nu 22 --v0-m 0 --nv 25"
F=16.755160819145562
# roi | cells | load of the ellipse, N | measured load, N
while IFS='|' read -r roi cells sim meas; do
    seat-map --ascii $G --roi "$roi" -i el.csv > map.txt || fail "seat-map --roi $roi: exit $?"
    line=$(sed -n 2p map.txt)
    want=$(awk -v r="$roi" -v n="$cells" -v l="$sim" 'BEGIN { printf "roi %s: %d cells, load %.4g N", r, n, l }')
    [ "$line" = "$want" ] || fail "seat-map --roi $roi: '$line', want '$want'"
    seat-compare --sensor mat.csv --pitch 0.02 --units kPa --u0 -0.22 --v0 0 \
        --roi "$roi" -i el.csv > cmp.csv || fail "seat-compare --roi $roi: exit $?"
    /usr/bin/python3 - "$roi" "$cells" "$sim" "$meas" <<'END' || exit 1
import csv, sys
roi, cells, sim, meas = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
head = None
for row in csv.reader(open("cmp.csv")):
    if row and row[0] == "#metric":
        head = row[1:]
    elif row and row[0] == "metric":
        m = dict(zip(head, row[1:]))
        bad = []
        if m["roi"] != roi: bad.append("roi " + m["roi"])
        if int(m["cells"]) != cells: bad.append("cells %s, want %d" % (m["cells"], cells))
        if abs(float(m["load_sim_N"]) - sim) > 1e-6 * sim: bad.append("load_sim_N %s, want %g" % (m["load_sim_N"], sim))
        if abs(float(m["load_meas_N"]) - meas) > 1e-9 * meas: bad.append("load_meas_N %s, want %g" % (m["load_meas_N"], meas))
        if bad:
            print("FAIL: seat-compare --roi %s: %s" % (roi, "; ".join(bad)))
            sys.exit(1)
        sys.exit(0)
print("FAIL: seat-compare --roi %s: no metric record" % roi)
sys.exit(1)
END
done <<END
0.08:0.2,-0.1:0.1|60|$F|24
0.14:0.2|66|$(awk -v f=$F 'BEGIN { printf "%.17g", f / 2 }')|26.4
0.14:0.2,-0.1:0.1|30|$(awk -v f=$F 'BEGIN { printf "%.17g", f / 2 }')|12
END
exit 0
