# seat-fit through the readers, on frames seatsim makes itself: seat-map
# rasters two cases of known tilt (0.3 and 0.7, eq 32) at 20 mm cells, the
# maps are written as a matrix CSV (first row the top of the backrest, u
# increasing along a row, as a mat lies by default) with Gaussian noise of
# 5 % of each frame's peak (numpy, seed 16; below zero clipped to 0), and
# seat-fit must give each tilt back within 0.03 - on the right side, which
# checks that the reader's placement and the model agree on left and right
# (u > 0 the occupant's left).  The library's own synthetic tests, with GSL
# noise and recline and posture too, are tests/unit/test_fit.c.
fail() { echo "FAIL: $*"; cat fit.csv 2>/dev/null | tail -5; exit 1; }
. "$TOP/tests/tools/python.inc"
py=$(python_with h5py numpy) || { echo "no python3 with h5py and numpy"; exit 77; }
seat-segment --tilt 0.3,0.7 | seat-forces | seat-contact |
    seat-map --du-m 0.02 --dv-m 0.02 --nv 25 -o maps.h5 || fail "seat-map"
"$py" - <<'PY' || fail "writing the frames"
import h5py, numpy
with h5py.File("maps.h5", "r") as f:
    p = f["maps/pressure"][...]          # [case, v, u], Pa; v = 0 the bottom
    assert abs(f["maps/pressure"].attrs["u0_m"] + p.shape[2] * 0.01) < 1e-9
rng = numpy.random.default_rng(16)
with open("frames.csv", "w") as out:
    for k in range(p.shape[0]):
        m = p[k] + rng.normal(0, 0.05 * p[k].max(), p[k].shape)
        m = numpy.clip(m, 0, None)[::-1]  # first row: the top
        if k:
            out.write("\n")
        for row in m:
            out.write(",".join("%.1f" % x for x in row) + "\n")
PY
seat-fit --sensor frames.csv --pitch 0.02 --units Pa --v0 0 -o fit.csv || fail "seat-fit"
awk -F, '/^#fit/ {for (i = 2; i <= NF; i++) c[$i] = i}
    $1 == "fit" {n++; want = n == 1 ? 0.3 : 0.7; d = $c["tilt"] - want
                 printf "frame %d: tilt %.4f (made with %.1f), misfit %.4f, se %.4f\n", $c["frame"], $c["tilt"], want, $c["misfit"], $c["se_tilt"]
                 if (d < -0.03 || d > 0.03 || $c["edge"] != 0) bad = 1}
    END {if (n != 2 || bad) exit 1}' fit.csv || fail "tilt not recovered"
