# The whole survey at two reclines: one case per subject per angle, the
# subject in the body column (ansur2:SEX:ID), every id twice; the printed
# percentiles of peak pressure and contact area agree with numpy.percentile
# over the archive's own ellipse records; the figure is a PNG.
. "$TOP/tests/tools/python.inc"
py=$(python_with h5py numpy) || { echo "python3 h5py not installed"; exit 77; }
seat-pipeline --population ansur2 --recline 110,135 -o pop.h5 > summary.txt || exit 1
grep -q '^population summary: 12136 cases, 0 failed' summary.txt || { cat summary.txt; exit 1; }
[ "$(head -c 4 pop-population.png | od -An -c | tr -d ' ')" = '211PNG' ] || { echo "no PNG"; exit 1; }
grep -q ansur2 population.gp && { echo "a subject in the gnuplot script"; exit 1; }
"$py" - "$SEAT_DATASETS/ansur2/ansur2.csv" <<'PY' || exit 1
import collections, csv, math, sys
import h5py, numpy
rows = [r for r in csv.reader(l for l in open(sys.argv[1]) if not l.startswith("##"))][1:]
want = sorted("ansur2:%s:%s" % (r[1], r[0]) for r in rows)
f = h5py.File("pop.h5", "r")
c = f["records/case"]
body = [b.decode() for b in c["body"][()]]
rec = c["recline_deg"][()]
assert len(body) == 2 * 6068, len(body)
n = collections.Counter(body)
assert sorted(n) == want, "ids differ from the file"
assert set(n.values()) == {2}, "an id not twice"
for a in (110, 135):
    assert sorted(b for b, r in zip(body, rec) if r == a) == want, a
# peak p0 and area per case from the ellipses
e = f["records/ellipse"]
peak = collections.defaultdict(float); area = collections.defaultdict(float)
for cid, p0, ea, eb in zip(e["case"][()], e["p0_Pa"][()], e["a_m"][()], e["b_m"][()]):
    peak[cid] = max(peak[cid], p0); area[cid] += math.pi * ea * eb
ids = c["id"][()]
summ = {}
for line in open("summary.txt"):
    w = line.split()
    if len(w) == 9 and w[0] == "normal":
        cur = float(w[1]); summ[(cur, w[3])] = [float(x) for x in w[4:]]
    elif len(w) == 6 and w[0] == "area_cm2":
        summ[(cur, "area_cm2")] = [float(x) for x in w[1:]]
for a in (110, 135):
    sel = [i for i, r in zip(ids, rec) if r == a]
    pk = numpy.percentile([peak[i] / 1000 for i in sel], [5, 25, 50, 75, 95])
    ar = numpy.percentile([area[i] * 1e4 for i in sel], [5, 25, 50, 75, 95])
    for name, ref in (("peak_kPa", pk), ("area_cm2", ar)):
        got = summ[(a, name)]
        for g, r in zip(got, ref):
            assert abs(g - r) <= 1e-3 * abs(r), (a, name, got, list(ref))
PY
grep -q '^  peak_kPa  min .* ansur2:\(fe\)*male:[0-9]* (normal, 1[13][05] deg)$' summary.txt || { cat summary.txt; exit 1; }
exit 0
