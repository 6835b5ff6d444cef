# The maps' chunks, compressed on the archive's threads (libdeflate) and
# stored with H5Dwrite_chunk, are what HDF5's own filters read: h5py reads
# /maps/pressure (deflate level 2, Fletcher32, no shuffle, a map a chunk);
# every stored chunk is a zlib stream that Python's zlib (not the writer's
# library) inflates to that map's bytes, followed by the Fletcher32 of the
# compressed bytes (computed here after HDF5's H5_checksum_fletcher32);
# the same cells written again through HDF5's own filters (h5py) read back
# bit for bit; h5dump -p names the filters and reads every cell (skipped
# when h5py is not installed).
. "$CASE_DIR/lib.inc"
need seat-pipeline h5dump
. "$TOP/tests/tools/python.inc"
py=$(python_with h5py) || { echo "skip: python3 h5py not installed"; exit 77; }
seat-pipeline --posture normal,erected --recline 90:180:10 --tilt 0.3,0.5 \
    -q --no-progress -o run.h5 || fail "seat-pipeline exited $?"
"$py" - <<'PY' || fail "h5py: the chunks are not HDF5's deflate + Fletcher32"
import struct, zlib
import h5py, numpy as np

def fletcher32(b):
    # HDF5 H5_checksum_fletcher32: big-endian 16-bit words, an odd last
    # byte as the high byte of a word, sums folded mod 65535
    s1 = s2 = 0
    n = len(b)
    for i in range(0, n - n % 2, 2):
        s1 = (s1 + (b[i] << 8 | b[i + 1])) % 65535
        s2 = (s2 + s1) % 65535
    if n % 2:
        s1 = (s1 + (b[-1] << 8)) % 65535
        s2 = (s2 + s1) % 65535
    return (s2 << 16) | s1

f = h5py.File("run.h5", "r")
d = f["maps/pressure"]
n, nv, nu = d.shape
assert n == 2 * 10 * 2, d.shape
assert d.chunks == (1, nv, nu), d.chunks
assert not d.shuffle and d.fletcher32, (d.shuffle, d.fletcher32)
assert d.compression == "gzip" and d.compression_opts == 2, d.compression
cells = d[...]
assert np.isfinite(cells).any() and (cells > 0).any()
for k in range(n):
    mask, raw = d.id.read_direct_chunk((k, 0, 0))
    assert mask == 0, (k, mask)
    body, (sum_,) = raw[:-4], struct.unpack("<I", raw[-4:])
    assert zlib.decompress(body) == cells[k].astype("<f4").tobytes(), k
    # HDF5 folds a sum of 0xffff to 0: equal modulo 65535 per half
    got = fletcher32(body)
    assert (got & 0xffff) % 65535 == (sum_ & 0xffff) % 65535, k
    assert (got >> 16) % 65535 == (sum_ >> 16) % 65535, k
g = h5py.File("plain.h5", "w")
p = g.create_dataset("pressure", data=cells, chunks=(1, nv, nu),
                     compression="gzip", compression_opts=2, fletcher32=True)
g.flush()
pa = d.id.get_create_plist()
pb = p.id.get_create_plist()
fa = [pa.get_filter(i)[:3] for i in range(pa.get_nfilters())]
fb = [pb.get_filter(i)[:3] for i in range(pb.get_nfilters())]
assert fa == fb, (fa, fb)
assert np.array_equal(cells.view(np.uint32), p[...].view(np.uint32))
PY
h5dump -p -H -d /maps/pressure run.h5 > head.txt || fail "h5dump exited $?"
grep -q 'COMPRESSION DEFLATE { LEVEL 2 }' head.txt || fail "no DEFLATE 2"
grep -q 'CHECKSUM FLETCHER32' head.txt || fail "no FLETCHER32"
! grep -q 'SHUFFLE' head.txt || fail "shuffle is back"
grep -q 'CHUNKED ( 1, 100, 88 )' head.txt || fail "not a map a chunk"
# h5dump decodes every chunk (its Fletcher32 checked) without an error
h5dump -d /maps/pressure run.h5 > all.txt || fail "h5dump -d exited $?"
grep -q 'DATASPACE  SIMPLE { ( 40, 100, 88 )' all.txt || fail "h5dump: not 40 maps"
