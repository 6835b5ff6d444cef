# Dimension scales and attributes go along into a virtual merge: the
# shards' `v` coordinate scale on /maps/pressure's dimension 1 and `case`
# scale on dimension 0 (the archive's own since format_version 2), and an
# attribute given with h5py, read back from the merge with the same scales
# attached and the same values.
. "$CASE_DIR/lib.inc"
need seat-pipeline
. "$TOP/tests/tools/python.inc"
py=$(python_with h5py numpy) || { echo "skip: python3 h5py not installed"; exit 77; }
S='--recline 90:180:10'
for k in 1 2; do seat-pipeline $S --shard $k/2 -o s$k.h5 || fail "shard $k"; done
"$py" - <<'PY' || fail "cannot add an attribute with h5py"
import h5py, numpy
for name in ("s1.h5", "s2.h5"):
    f = h5py.File(name, "r+")
    p = f["maps/pressure"]
    # format_version 2 archives carry the scales themselves (archive_dims.c)
    assert [d.name for d in p.dims[1].values()] == ["/maps/v"]
    assert [d.name for d in p.dims[0].values()] == ["/maps/case"]
    p.attrs["note"] = numpy.float32(-1.5)
    f.close()
PY
seat-pipeline merge --virtual -o v.h5 s1.h5 s2.h5 || fail "merge --virtual exited $?"
"$py" - <<'PY' || fail "the scales did not come along"
import h5py, numpy
f, s = h5py.File("v.h5", "r"), h5py.File("s1.h5", "r")
p = f["maps/pressure"]
assert p.shape[0] == 10, p.shape
assert [d.name for d in p.dims[1].values()] == ["/maps/v"], list(p.dims[1].keys())
assert [d.name for d in p.dims[0].values()] == ["/maps/case"], list(p.dims[0].keys())
assert p.dims[1].keys() == ["v"], p.dims[1].keys()
assert numpy.array_equal(f["maps/v"][...], s["maps/v"][...])
assert f["maps/v"].attrs["units"] in (b"m", "m")
assert p.attrs["note"] == numpy.float32(-1.5)
assert f["maps/case"][...].tolist()[:1] == s["maps/case"][...].tolist()[:1]
PY
