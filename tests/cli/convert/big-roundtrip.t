# 100 000 records through the archive and back are unchanged, byte for
# byte (the input is written in seat-convert's own form, so it must come
# back as it went in), and the peak memory of the writer and the reader
# does not grow from 50 000 to 100 000 records (getrusage through python3,
# when there is one).  Memory rises until every kind's column buffers hold
# a chunk (16384 rows: the segment kind reaches it at about 45 000
# records), then stays flat; tests/tools/archive_mem.sh shows 10k/100k/1M.
fail() { echo "big-roundtrip.t: $*"; exit 1; }
awk -v n=100000 -f "$CASE_DIR/gen-stream.awk" > in.csv || fail "awk"
recs=$(grep -vc '^#' in.csv)
[ "$recs" -eq 100000 ] || fail "generated $recs records, not 100000"
seat-convert -i in.csv | cmp - in.csv || fail "the generator's form is not seat-convert's"
seat-convert -i in.csv -o big.h5 || fail "stream to archive"
seat-convert -i big.h5 -o back.csv || fail "archive to stream"
cmp in.csv back.csv || fail "the round trip changed the stream"
. "$TOP/tests/tools/python.inc"
py=$(python_with) || { echo "no python3: memory not measured"; exit 0; }
# a sanitizer build keeps freed memory in quarantine: its peak says nothing
if ldd "$(command -v seat-convert)" 2>/dev/null | grep -q 'lib[at]san'; then
    echo "a sanitizer build: memory not measured"; exit 0
fi
awk -v n=50000 -f "$CASE_DIR/gen-stream.awk" > small.csv
seat-convert -i small.csv -o small.h5 || fail "small archive"
"$py" - <<'PY' || exit 1
import os, sys
sys.path.insert(0, os.path.join(os.environ["TOP"], "tests", "tools"))
from peak_kb import peak_kb  # noqa: E402 (tests/tools/peak_kb.py)
w50 = peak_kb(["seat-convert", "-i", "small.csv", "-o", "w50.h5"])
w100 = peak_kb(["seat-convert", "-i", "in.csv", "-o", "w100.h5"])
r50 = peak_kb(["seat-convert", "-i", "small.h5"])
r100 = peak_kb(["seat-convert", "-i", "big.h5"])
print("peak RSS kB: writer 50k %d, 100k %d; reader 50k %d, 100k %d"
      % (w50, w100, r50, r100))
# flat: twice the records may not cost more than 2 MB more (each column's
# buffer alone is 128 kB, so one more chunk held per column would show)
bad = [n for n, a, b in (("writer", w50, w100), ("reader", r50, r100))
       if b > a + 2048]
if bad:
    print("memory grows with the records:", bad); sys.exit(1)
PY
