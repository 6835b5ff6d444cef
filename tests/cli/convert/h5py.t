# python3 h5py reads the archive without this tool and rebuilds a table
# from /records/KIND (skipped when h5py is not installed).
. "$TOP/tests/tools/python.inc"
py=$(python_with h5py) || { echo "python3 h5py not installed"; exit 77; }
seat-convert -i "$CASE_DIR/sample.csv" -o run.h5 || exit 1
"$py" - <<'PY'
import math, sys
import h5py
f = h5py.File("run.h5", "r")
assert f.attrs["format"] == "seatsim-archive", f.attrs["format"]
assert int(f.attrs["format_version"]) == 2
seg = f["records/segment"]
cols = list(seg.attrs["columns"])
assert cols[:3] == ["case", "seg", "name"], cols
table = {c: seg[c][()] for c in cols}
assert list(table["seg"]) == [4, 5, 6], table["seg"]
assert list(table["mass_kg"]) == [12.5, 1.5, 3.0], table["mass_kg"]
assert seg["mass_kg"].attrs["units"] == "kg"
assert math.isnan(table["joint_deg"][1])          # an empty field: missing
assert math.isnan(table["lateral_m"][0]) and table["lateral_m"][2] == 0.25
names = seg["name"].asstr()[()]
assert list(names) == ["pelvis", "lumbar", "thoracic2"], names
note = seg["note"].asstr()[()][0]
assert note == 'a, "quoted" note', note
case = f["records/case"]
assert list(case["recline_deg"][()]) == [110.0, 100.0]
assert case["recline_deg"].attrs["units"] == "degree"
assert list(f["records/mystery/x"].asstr()[()]) == ["1,2", ""]
order = list(f["records/_order"][()])
assert order[0] == 0 and order.count(0) == 2, order   # two comments
print("ok")
PY
