# Every archive the project writes is also a netCDF-4 file (issue 17):
# ncdump -h reads it; netCDF4-python reads every variable of every group;
# xarray (netcdf4 engine) opens the root, each record group, /maps and
# each /sensor set as a dataset with named dimensions (no phony_dims) and
# the maps' u/v coordinates at the cell centres; every variable has
# long_name, every number units, every number that can be missing a
# _FillValue; the root has the CF attributes.  h5dump and h5py still read
# it.  What netCDF-C reads must equal what seat-convert gives back.
fail() { echo "FAIL: $*"; exit 1; }
for p in ncdump h5dump seat-convert seat-pipeline seat-map; do
    command -v $p >/dev/null || { echo "skip: no $p"; exit 77; }
done
. "$TOP/tests/tools/python.inc"
py=$(python_with xarray netCDF4 h5py) || { echo "skip: python3 xarray/netCDF4/h5py not installed"; exit 77; }

# a small sensor recording in the Sensomative layout (32 fields a line,
# the backrest's 12 sensors in fields 13-24)
"$py" -c '
for t in range(4):
    seat = [str((t + i) % 40) for i in range(12)]
    back = [str((t * 3 + i * 7) % 60 + 1) for i in range(12)]
    print(",".join(seat + back + ["0.0", "0.0", "0.08", "0.9", "0.39", "0.0", "0.0", "huit"]))
' > mat.csv
lay="$SEAT_DATASETS/sensors/sensomative-backrest.csv"

seat-convert -i "$TOP/tests/cli/convert/sample.csv" -o convert.h5 || fail "seat-convert"
seat-segment --recline 100,130 -o segment.h5 || fail "seat-segment -o"
seat-segment --recline 100,130 | seat-forces -o forces.h5 || fail "seat-forces -o"
seat-segment --recline 100,130 | seat-forces | seat-contact | seat-map -o map.h5 ||
    fail "seat-map -o"
seat-pipeline --posture normal,erected --recline 100:140:20 -o sweep.h5 ||
    fail "seat-pipeline sweep"
seat-pipeline --recline 120,130 --sensor mat.csv --sensor-layout "$lay" \
    --roi 0.08:0.2 -o sensor.h5 || fail "seat-pipeline --sensor"
seat-pipeline --recline 110 --via-pipes -o pipes.h5 || fail "--via-pipes"
seat-convert -i sweep.h5 > sweep.csv
seat-pipeline ingest -i sweep.csv -o ingest.h5 || fail "ingest"
seat-pipeline --posture normal,erected --recline 100:140:20 --shard 1/2 -o s1.h5 &&
seat-pipeline --posture normal,erected --recline 100:140:20 --shard 2/2 -o s2.h5 &&
seat-pipeline merge -o merge.h5 s1.h5 s2.h5 || fail "merge"
seat-pipeline merge --virtual -o vmerge.h5 s1.h5 s2.h5 || fail "merge --virtual"
S="--recline 120,130 --sensor mat.csv --sensor-layout $lay --roi 0.08:0.2"
seat-pipeline $S --shard 1/2 -o ss1.h5 && seat-pipeline $S --shard 2/2 -o ss2.h5 &&
seat-pipeline merge -o smerge.h5 ss2.h5 ss1.h5 || fail "merge of --sensor shards"
seat-pipeline merge --virtual -o svmerge.h5 ss1.h5 ss2.h5 ||
    fail "merge --virtual of --sensor shards"
seat-frames --layout "$lay" mat.csv | seat-pipeline ingest --no-maps -o frames.h5 ||
    fail "frames through ingest"
all="frames convert segment forces map sweep sensor pipes ingest merge vmerge smerge svmerge"

for a in $all; do
    ncdump -h $a.h5 > $a.cdl 2>&1 || { head $a.cdl; fail "ncdump -h $a.h5"; }
    grep -q "^netcdf $a {" $a.cdl || fail "ncdump -h $a.h5: no header"
    grep -q 'phony_dim' $a.cdl && fail "$a.h5 has dimensions without scales"
    ncdump $a.h5 > /dev/null || fail "ncdump $a.h5 (the data)"
    h5dump -H $a.h5 > /dev/null || fail "h5dump -H $a.h5"
    seat-convert -i $a.h5 | grep -v '^##' > $a.stream || fail "seat-convert -i $a.h5"
done

"$py" - $all <<'PY' || exit 1
import math, sys
import h5py, netCDF4, numpy as np, xarray as xr

def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)

def groups(g, path=""):
    yield path, g
    for name, sub in g.groups.items():
        yield from groups(sub, path + "/" + name if path else name)

for a in sys.argv[1:]:
    f = a + ".h5"
    nc = netCDF4.Dataset(f)
    for attr, want in [("Conventions", "CF-1.10"), ("format", "seatsim-archive")]:
        if nc.getncattr(attr) != want:
            fail("%s: %s is %r" % (f, attr, nc.getncattr(attr)))
    for attr in ["title", "history", "source", "references"]:
        if not nc.getncattr(attr):
            fail("%s: no %s" % (f, attr))
    if "Liu" not in nc.references or "Human" not in nc.references:
        fail("%s: references %r" % (f, nc.references))
    if nc.command_line not in nc.history:
        fail("%s: history lacks the command line" % f)
    paths = []
    for path, g in groups(nc):
        paths.append(path)
        for name, v in g.variables.items():
            where = "%s:/%s/%s" % (f, path, name)
            data = v[...]  # reads every value (netCDF-C 4.9.0 crashed here)
            if "long_name" not in v.ncattrs():
                fail(where + ": no long_name")
            if v.dtype != str and v.dimensions and "units" not in v.ncattrs() \
                    and "comment" not in v.ncattrs():
                fail(where + ": a number without units")
            if v.dtype in (np.float64, np.int64, np.float32) and \
                    name not in ("u", "v") and \
                    "_FillValue" not in v.ncattrs() and \
                    "NAME" not in v.ncattrs():
                fail(where + ": no _FillValue")
    nc.close()
    for path in paths:
        ds = xr.open_dataset(f, group=path or None, engine="netcdf4")
        for d in ds.sizes:
            if d.startswith("phony_dim"):
                fail("%s:/%s: %s" % (f, path, d))
        ds.load()
        ds.close()
    # what netCDF-C reads is what seat-convert reads
    stream = [l.rstrip("\n").split(",") for l in open(a + ".stream")
              if l[:1] not in "#"]
    for kind, col, conv in [("case", "id", str), ("force", "fn_N", float)]:
        if "records/" + kind not in paths:
            continue
        ds = xr.open_dataset(f, group="records/" + kind, engine="netcdf4")
        header = next(l for l in open(a + ".stream") if l.startswith("#" + kind + ","))
        j = header.rstrip("\n").split(",").index(col)
        want = [conv(r[j]) for r in stream if r[0] == kind]
        got = [conv(x) for x in ds[col].values]
        if got != want:
            fail("%s: records/%s/%s: netCDF %s, stream %s" % (f, kind, col, got[:3], want[:3]))
        if ds.sizes[kind] != len(want):
            fail("%s: dimension %s is %d, %d records" % (f, kind, ds.sizes[kind], len(want)))
    if "maps" in paths:
        ds = xr.open_dataset(f, group="maps", engine="netcdf4")
        p = ds["pressure"]
        if p.dims != ("case", "v", "u"):
            fail("%s: pressure dims %s" % (f, p.dims))
        a_ = p.attrs
        u_want = a_["u0_m"] + (np.arange(ds.sizes["u"]) + 0.5) * a_["du_m"]
        v_want = a_["v0_m"] + (np.arange(ds.sizes["v"]) + 0.5) * a_["dv_m"]
        if not (np.allclose(ds["u"].values, u_want, rtol=0, atol=1e-12) and
                np.allclose(ds["v"].values, v_want, rtol=0, atol=1e-12)):
            fail("%s: u/v are not the cell centres" % f)
        if ds["u"].attrs["units"] != "m" or p.attrs["units"] != "Pa":
            fail("%s: units of u or pressure" % f)
        ids = list(ds["case"].values)
        with h5py.File(f) as h:
            if ids != list(h["maps/case"].asstr()[()]):
                fail("%s: case coordinate differs from h5py's" % f)
            if not np.array_equal(p.values, h["maps/pressure"][()], equal_nan=True):
                fail("%s: pressure differs from h5py's" % f)
        # one map by its case id, the point of a coordinate
        one = ds["pressure"].sel(case=ids[-1]).values
        if one.shape != (ds.sizes["v"], ds.sizes["u"]):
            fail("%s: sel(case=...) shape %s" % (f, one.shape))
    if a in ("sensor", "smerge", "svmerge"):
        ds = xr.open_dataset(f, group="sensor/mat.csv", engine="netcdf4")
        if ds["frames"].dims != ("frame", "v", "u") or ds["frames"].attrs["units"] != "counts":
            fail("%s: sensor frames %s %s" % (f, ds["frames"].dims, ds["frames"].attrs))
        me = xr.open_dataset(f, group="records/metric", engine="netcdf4")
        if me["load_meas_raw_m2"].attrs.get("units") != "counts m2":
            fail("%s: load_meas_raw_m2 units %r" % (f, me["load_meas_raw_m2"].attrs.get("units")))
    if a == "frames":
        fr = xr.open_dataset(f, group="records/frame", engine="netcdf4")
        for col in ["sum", "peak", "mean"]:
            if fr[col].attrs.get("units") != "counts":  # the mat reads raw
                fail("%s: frame %s units %r" % (f, col, fr[col].attrs.get("units")))
print("ok")
PY
