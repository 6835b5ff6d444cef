# The maps' chunks, compressed on the archive's threads and stored with
# H5Dwrite_chunk, are what HDF5's own filter pipeline makes: h5py reads
# /maps/pressure (shuffle, deflate level 1, Fletcher32, a map a chunk),
# writes its values again through HDF5's filters (plain H5Dwrite) with the
# same settings, and every chunk's stored bytes and every cell are the same;
# h5dump -p names the same filters (skipped when h5py is not installed).
. "$CASE_DIR/lib.inc"
need seat-pipeline h5dump
py=
for p in python3 /usr/bin/python3; do
    if command -v "$p" >/dev/null 2>&1 && "$p" -c 'import h5py' 2>/dev/null; then
        py=$p; break
    fi
done
[ -n "$py" ] || { echo "skip: python3 h5py not installed"; exit 77; }
seat-pipeline --posture normal,erected --recline 90:180:10 --tilt 0.3,0.5 \
    -q --no-progress -o run.h5 || fail "seat-pipeline exited $?"
"$py" - <<'PY' || fail "h5py: the chunks differ from HDF5's own"
import h5py, numpy as np
f = h5py.File("run.h5", "r")
d = f["maps/pressure"]
n, nv, nu = d.shape
assert n == 2 * 10 * 2, d.shape
assert d.chunks == (1, nv, nu), d.chunks
assert d.shuffle and d.fletcher32, (d.shuffle, d.fletcher32)
assert d.compression == "gzip" and d.compression_opts == 1, d.compression
cells = d[...]
assert np.isfinite(cells).any() and (cells > 0).any()
g = h5py.File("plain.h5", "w")
p = g.create_dataset("pressure", data=cells, chunks=(1, nv, nu),
                     shuffle=True, compression="gzip", compression_opts=1,
                     fletcher32=True)
g.flush()
pa = d.id.get_create_plist()
pb = p.id.get_create_plist()
fa = [pa.get_filter(i)[:3] for i in range(pa.get_nfilters())]
fb = [pb.get_filter(i)[:3] for i in range(pb.get_nfilters())]
assert fa == fb, (fa, fb)
for k in range(n):
    ma, ba = d.id.read_direct_chunk((k, 0, 0))
    mb, bb = p.id.read_direct_chunk((k, 0, 0))
    assert ma == 0 and mb == 0 and ba == bb, k
assert np.array_equal(cells.view(np.uint32), p[...].view(np.uint32))
PY
h5dump -p -H -d /maps/pressure run.h5 > head.txt || fail "h5dump exited $?"
grep -q 'PREPROCESSING SHUFFLE' head.txt || fail "no SHUFFLE"
grep -q 'COMPRESSION DEFLATE { LEVEL 1 }' head.txt || fail "no DEFLATE 1"
grep -q 'CHECKSUM FLETCHER32' head.txt || fail "no FLETCHER32"
grep -q 'CHUNKED ( 1, 100, 88 )' head.txt || fail "not a map a chunk"
