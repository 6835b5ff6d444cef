# merge --virtual joins shards as HDF5 virtual datasets: it reads back the
# same records and maps as the copied merge and the one-process run, it is
# much smaller than the copy, it keeps working when the folder moves (the
# shards are named relative to it), and a missing shard is exit 66, not
# fill values.  The second sweep has a failing case in one shard only, so
# the shards' headers differ (an `error` kind in one of them) and _order
# is renumbered.  In the first sweep shard 1 holds body `paper` only and
# shard 3 `male-p95` only: their string columns have different widths.
. "$CASE_DIR/lib.inc"
need seat-pipeline seat-convert h5dump
# maps with their shapes' maximum left out (a virtual dataset has a fixed one)
vmaps() { maps "$1" | grep -v 'DATASPACE'; }
S='--body paper,male-p95 --posture normal,erected --recline 90:180:10'
seat-pipeline $S -o whole.h5 || fail "whole run exited $?"
for k in 1 2 3; do seat-pipeline $S --shard $k/3 -o s$k.h5 || fail "shard $k"; done
seat-pipeline merge -o copied.h5 s1.h5 s2.h5 s3.h5 || fail "merge exited $?"
seat-pipeline merge --virtual -o virtual.h5 s3.h5 s1.h5 s2.h5 || fail "merge --virtual exited $?"
same_archive whole.h5 copied.h5
records whole.h5 > w.rec; records virtual.h5 > v.rec
cmp w.rec v.rec || { diff w.rec v.rec | head; fail "virtual records differ"; }
vmaps whole.h5 > w.maps; vmaps virtual.h5 > v.maps; vmaps copied.h5 > c.maps
[ -s w.maps ] && cmp w.maps v.maps && cmp w.maps c.maps || fail "maps differ"
# comments (the shards' provenance) too: copied and virtual give one stream
seat-convert -i copied.h5 > c.all; seat-convert -i virtual.h5 > v.all
cmp c.all v.all || fail "copied and virtual streams differ"
h5dump -p -d /maps/pressure virtual.h5 | grep -q 'VIRTUAL' || fail "/maps/pressure is not virtual"
[ $(wc -c < virtual.h5) -lt $(($(wc -c < copied.h5) / 3)) ] || fail "the virtual merge is not small"
# h5py reads the virtual datasets as the copied ones, every column and map
. "$TOP/tests/tools/python.inc"
py=$(python_with h5py numpy)
if [ -n "$py" ]; then
    "$py" - <<'PY' || fail "h5py: the virtual merge differs from the copied one"
import h5py, numpy
c, v = h5py.File("copied.h5", "r"), h5py.File("virtual.h5", "r")
names = []
c.visititems(lambda n, o: names.append(n) if isinstance(o, h5py.Dataset) else None)
assert len(names) > 20, names
for n in names:
    a, b = c[n][...], v[n][...]
    if a.dtype.kind == "f":
        assert numpy.array_equal(a, b, equal_nan=True), n
    elif a.dtype.kind == "S":
        assert [x.rstrip(b"\0") for x in a] == [x.rstrip(b"\0") for x in b], n
    else:
        assert (a == b).all(), n
PY
fi
# the folder moves: still the same
mkdir -p moved/deep && cp virtual.h5 s1.h5 s2.h5 s3.h5 moved/deep/
(cd / && seat-convert -i "$OLDPWD/moved/deep/virtual.h5") | grep -v '^##' > m.rec
cmp w.rec m.rec || fail "moved virtual merge differs"
# a shard missing: exit 66 naming it
rm moved/deep/s2.h5
seat-convert -i moved/deep/virtual.h5 > /dev/null 2> err; st=$?
[ $st = 66 ] || fail "missing shard: exit $st, want 66"
grep -q 'shard s2.h5 is missing' err || { cat err; fail "message"; }

# shards whose headers differ: a failing case in shard 2 of 3
{ echo '#case,id,posture,recline_deg,stature_m,mass_kg,tilt,friction,seat,body,waist_m,chest_m'
  for r in 100 120 200 140 150 160; do
      echo "case,r$r,normal,$r,1.75,85,0.5,0.3,economy,paper,0.8128,1.1176"
  done; } > cases.csv
seat-pipeline -q -i cases.csv -o cwhole.h5; [ $? = 65 ] || fail "case file run: want 65"
for k in 1 2 3; do seat-pipeline -q -i cases.csv --shard $k/3 -o c$k.h5; done
[ -f c2.h5 ] || fail "no shard 2"
seat-pipeline merge --virtual -o cvirtual.h5 c1.h5 c2.h5 c3.h5 || fail "merge --virtual of the case file exited $?"
seat-pipeline merge -o ccopied.h5 c1.h5 c2.h5 c3.h5 || fail "merge of the case file exited $?"
records cwhole.h5 > cw.rec; records cvirtual.h5 > cv.rec; records ccopied.h5 > cc.rec
grep -q '^error,r200,' cv.rec || fail "no error record in the virtual merge"
cmp cw.rec cv.rec && cmp cw.rec cc.rec || { diff cw.rec cv.rec | head; fail "case-file merges differ"; }
vmaps cwhole.h5 > cw.maps; vmaps cvirtual.h5 > cv.maps
cmp cw.maps cv.maps || fail "case-file maps differ"
