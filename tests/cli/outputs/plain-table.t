# seat-convert --kind: one record kind as a plain table.  Python's csv
# module (and pandas, and miller) read it; every value equals the stream's
# field text (the stream parsed here independently, by the csv module), the
# number of rows is the number of records of the kind, from a stream and
# from an archive; quoting survives; TSV refuses a tab or a newline; an
# unknown kind or column is 65 with a message, a bad option 64.
fail() { echo "FAIL: $*"; exit 1; }
. "$TOP/tests/tools/python.inc"
py=$(python_with pandas) || fail "python3 with pandas not found" # DEB_PKGS has python3-pandas, miller
command -v mlr >/dev/null || fail "mlr (miller) not found"
seat-segment --recline 120,150 --posture normal,slouched | seat-forces | seat-contact > s.csv || fail "stages"
seat-convert -i s.csv -o s.h5 || fail "archive"
seat-convert -i s.csv --kind ellipse > all.csv || fail "--kind ellipse: $?"
seat-convert -i s.h5 --kind ellipse > all-h5.csv || fail "--kind ellipse from the archive"
seat-convert -i s.csv --kind ellipse --columns case,seg,p0_Pa > some.csv || fail "--columns"
seat-convert -i s.h5 --kind force --format tsv -o force.tsv || fail "--format tsv"
"$py" - <<'PY' || exit 1
import csv, sys
def fail(m): print("FAIL:", m); sys.exit(1)
head, recs = {}, {}
with open("s.csv", newline="") as f:
    for row in csv.reader(f):
        if not row or row[0].startswith("##"): continue
        if row[0].startswith("#"): head[row[0][1:]] = row[1:]; continue
        recs.setdefault(row[0], []).append(dict(zip(head[row[0]], row[1:])))
def check(path, kind, cols, delim=","):
    with open(path, newline="") as f:
        rows = list(csv.reader(f, delimiter=delim))
    if rows[0] != cols: fail(f"{path}: header {rows[0]}, want {cols}")
    want = recs[kind]
    if len(rows) - 1 != len(want): fail(f"{path}: {len(rows)-1} rows, {len(want)} {kind} records")
    for i, (got, w) in enumerate(zip(rows[1:], want)):
        for c, v in zip(cols, got):
            if v != w[c]: fail(f"{path}: row {i+1} {c} = {v!r}, the stream has {w[c]!r}")
check("all.csv", "ellipse", head["ellipse"])
check("all-h5.csv", "ellipse", head["ellipse"])
check("some.csv", "ellipse", ["case", "seg", "p0_Pa"])
check("force.tsv", "force", head["force"], "\t")
import pandas as pd
df = pd.read_csv("some.csv", float_precision="round_trip")  # exact doubles
if list(df.columns) != ["case", "seg", "p0_Pa"] or len(df) != len(recs["ellipse"]): fail("pandas shape")
for got, w in zip(df["p0_Pa"], recs["ellipse"]):
    if got != float(w["p0_Pa"]): fail(f"pandas p0_Pa {got} != {w['p0_Pa']}")
if str(df["p0_Pa"].dtype) != "float64": fail("pandas: p0_Pa is not numeric")
PY
n=$(mlr --icsv --ojson cat all.csv | grep -c '"p0_Pa"') || fail "mlr"
[ "$n" = "$(grep -c '^ellipse,' s.csv)" ] || fail "mlr reads $n ellipses"

# Text that needs quoting, in a kind of its own; TSV refuses it.
printf '#note,case,text,n\nnote,c1,"a, b ""q""",1\nnote,c2,"two\nlines",2\nnote,c3,plain,\n' > notes.csv
seat-convert -i notes.csv --kind note > notes.out || fail "notes"
"$py" -c '
import csv,sys
rows = list(csv.reader(open("notes.out", newline="")))
want = [["case","text","n"],["c1","a, b \"q\"","1"],["c2","two\nlines","2"],["c3","plain",""]]
sys.exit(0 if rows == want else "notes: %r" % rows)' || fail "quoting"
seat-convert -i notes.csv --kind note --format tsv > t.out 2> err; st=$?
[ $st = 65 ] || fail "tsv with a newline: status $st"
grep -q "notes.csv:3: column 'text' holds a tab or a line end" err || fail "tsv message: $(cat err)"
seat-convert -i notes.csv --kind note --columns n,case --format tsv > t.out || fail "tsv without text"
[ "$(cat t.out)" = "$(printf 'n\tcase\n1\tc1\n2\tc2\n\tc3')" ] || fail "tsv columns: $(cat t.out)"

# Errors.
seat-convert -i s.csv --kind elipse > o 2> err; st=$?
[ $st = 65 ] || fail "unknown kind: status $st"
grep -q "s.csv: no record of kind 'elipse' (the kinds there: case, segment, force, ellipse, balance)" err ||
    fail "unknown kind: $(cat err)"
seat-convert -i s.h5 --kind ellipse --columns case,p0 > o 2> err; st=$?
[ $st = 65 ] || fail "unknown column: status $st"
grep -q "kind 'ellipse' has no column 'p0'" err || fail "unknown column: $(cat err)"
[ -s o ] && fail "unknown column: output written"
seat-convert -i s.csv --kind ellipse -o bad.csv --columns case,nope 2> err
[ -e bad.csv ] && fail "a failed --kind left bad.csv"
for args in "--columns case" "--kind ellipse --format xlsx" "--kind ellipse --columns case,,seg" \
            "--kind ellipse --columns seg,seg" "--kind ellipse -o x.h5"; do
    seat-convert -i s.csv $args > o 2> err; st=$?
    [ $st = 64 ] || fail "seat-convert $args: status $st, want 64"
done
exit 0
