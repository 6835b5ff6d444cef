# The record columns, compressed on the archive's threads (libdeflate) and
# stored with H5Dwrite_chunk, read back through stock HDF5 readers equal to
# the stage programs' own text: the same sweep through seat-segment |
# seat-forces | seat-contact gives the stream, and h5py's value of every
# column of every record kind of the in-process archive equals the text's
# number (Python's float(), empty = NaN) or text.  20 259 segment and force
# rows: a full chunk (16 384 rows) and a part one; h5dump reads every
# column too (skipped when h5py is not installed).
. "$CASE_DIR/lib.inc"
need seat-pipeline seat-segment seat-forces seat-contact h5dump
. "$TOP/tests/tools/python.inc"
py=$(python_with h5py) || { echo "skip: python3 h5py not installed"; exit 77; }
sweep="--recline 90:180:0.04"
seat-pipeline $sweep --no-maps -q --no-progress -o run.h5 || fail "seat-pipeline exited $?"
seat-segment $sweep | seat-forces | seat-contact > stream.csv || fail "the stage programs failed"
"$py" - <<'PY' || fail "h5py: a column differs from the stream"
import csv, math
import h5py, numpy as np
rows, heads = {}, {}
with open("stream.csv", newline="") as fh:
    for r in csv.reader(fh):
        if not r or r[0].startswith("##"):
            continue
        if r[0].startswith("#"):
            heads[r[0][1:]] = r[1:]
            continue
        rows.setdefault(r[0], []).append(r[1:])
f = h5py.File("run.h5", "r")
assert len(rows["segment"]) == 9 * 2251, len(rows["segment"])
checked = 0
for kind, recs in rows.items():
    g = f["records/" + kind]
    for j, col in enumerate(heads[kind]):
        d = g[col]
        text = [r[j] for r in recs]
        assert d.shape == (len(recs),), (kind, col, d.shape)
        if d.dtype.kind == "f":
            want = np.array([float(t) if t else math.nan for t in text])
            got = d[()]
            same = (got == want) | (np.isnan(got) & np.isnan(want))
            assert same.all(), (kind, col, np.argmin(same))
            assert d.fletcher32 and d.compression == "gzip", (kind, col)
        elif d.dtype.kind == "i":
            want = np.array([int(t) for t in text], dtype=np.int64)
            assert np.array_equal(d[()], want), (kind, col)
        else:
            assert list(d.asstr()[()]) == text, (kind, col)
        checked += 1
assert checked > 40, checked
PY
for c in segment/x0_m force/fn_N ellipse/p0_Pa case/recline_deg; do
    h5dump -d "/records/$c" run.h5 > d.txt || fail "h5dump -d /records/$c exited $?"
done
grep -q 'DATASPACE  SIMPLE { ( 2251 ) / ( H5S_UNLIMITED ) }' d.txt ||
    { head -n 5 d.txt; fail "h5dump: recline_deg is not 2251 rows"; }
