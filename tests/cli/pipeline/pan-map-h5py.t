# /maps/pan, read back with h5py: seat-pipeline --model paper,seat writes
# the seat pan's map of every case beside /maps/pressure (rows shared,
# dimension `case`), chunked and compressed like it, with its own
# coordinates x (forward from the hinge line) and u_pan, in Pa.
# Independent checks:
#   - each seat-model case: the pan map's integral (sum of cells x cell
#     area; the map is map_winkler's raster) equals the normal load the
#     model states for the pan, the sum of its pan ellipses' F_N (each the
#     patch's clipped force by GSL quadrature, ws_patch_clip), within the
#     raster's tolerance (MAPW_CELL_TOL x p0 a cell, float32 cells);
#   - the pan's and the backrest's integrals sum to the balance record's
#     map_N; the balance's pan_N, the magnitude of the pan's resultant
#     (normal and friction), is not below the normal part;
#   - a paper case has no pan map: its row is NaN (the fill value), and
#     its /maps/pressure row is bit for bit the row of the same case run
#     without the seat model;
#   - an archive of paper cases only has no /maps/pan.
. "$CASE_DIR/lib.inc"
need seat-pipeline
. "$TOP/tests/tools/python.inc"
py=$(python_with h5py) || { echo "skip: python3 h5py not installed"; exit 77; }
seat-pipeline --model paper,seat --recline 90,120,150 --posture normal,erected \
    -q --no-progress -o both.h5 || fail "seat-pipeline --model paper,seat exited $?"
seat-pipeline --recline 90,120,150 --posture normal,erected \
    -q --no-progress -o paper.h5 || fail "seat-pipeline exited $?"
"$py" - <<'PY' || fail "h5py: /maps/pan"
import h5py, numpy as np
def col(f, kind, name):
    v = f["records/%s/%s" % (kind, name)][...]
    return [x.decode() if isinstance(x, bytes) else x for x in v]
f = h5py.File("both.h5", "r")
p = h5py.File("paper.h5", "r")
assert "maps/pan" not in p, "a paper-only archive has /maps/pan"
pan, back = f["maps/pan"], f["maps/pressure"]
n, nx, nu = pan.shape
assert n == back.shape[0] == 12, (pan.shape, back.shape)
assert pan.chunks == (1, nx, nu) and pan.compression == back.compression, \
    (pan.chunks, pan.compression)
assert pan.attrs["units"] in (b"Pa", "Pa")
dims = [pan.dims[i][0].name for i in range(3)]
assert dims == ["/maps/case", "/maps/x", "/maps/u_pan"], dims
x, u = f["maps/x"][...], f["maps/u_pan"][...]
dx, du = float(pan.attrs["dx_m"]), float(pan.attrs["du_m"])
assert len(x) == nx and len(u) == nu
assert abs(x[0] - (pan.attrs["x0_m"] + dx / 2)) < 1e-12
assert abs(u[0] - (pan.attrs["u0_m"] + du / 2)) < 1e-12
cell = dx * du
ids = [c.decode() for c in f["maps/case"][...]]
model = dict(zip(col(f, "case", "id"), col(f, "case", "model")))
bal = {k: i for i, k in enumerate(col(f, "balance", "case"))}
pan_N, map_N = col(f, "balance", "pan_N"), col(f, "balance", "map_N")
el_case, el_surf, el_F = (col(f, "ellipse", c) for c in ("case", "surface", "F_N"))
el_p0 = col(f, "ellipse", "p0_Pa")
paper_rows = {}
pids = [c.decode() for c in p["maps/case"][...]]
pcase = dict(zip(col(p, "case", "id"), zip(col(p, "case", "recline_deg"), col(p, "case", "posture"))))
fcase = dict(zip(col(f, "case", "id"), zip(col(f, "case", "recline_deg"), col(f, "case", "posture"))))
for i, cid in enumerate(pids):
    paper_rows[pcase[cid]] = p["maps/pressure"][i]
n_seat = 0
for i, cid in enumerate(ids):
    m = pan[i].astype(np.float64)
    b = bal[cid]
    if model[cid] == "paper":
        assert np.isnan(m).all(), (cid, "a pan map for a paper case")
        ref = paper_rows[fcase[cid]]
        assert np.array_equal(back[i].view(np.uint32), ref.view(np.uint32)), \
            (cid, "paper map differs from the paper-only run")
        continue
    n_seat += 1
    assert np.isfinite(m).all() and (m >= 0).all(), cid
    total = m.sum() * cell
    F = sum(F for c, s, F in zip(el_case, el_surf, el_F) if c == cid and s == "pan")
    p0 = max([q for c, s, q in zip(el_case, el_surf, el_p0) if c == cid and s == "pan"] + [0])
    tol = 1e-5 * max(F, 1.0) + 1e-8 * p0 * m.size * cell
    assert F > 0, (cid, "no load on the pan")
    assert abs(total - F) <= tol, (cid, total, F)
    assert pan_N[b] >= total - tol, (cid, total, pan_N[b])
    both = total + back[i].astype(np.float64).sum() * float(back.attrs["du_m"]) * float(back.attrs["dv_m"])
    assert abs(both - map_N[b]) <= tol + 1e-5 * map_N[b], (cid, both, map_N[b])
assert n_seat == 6, n_seat
PY
exit 0
