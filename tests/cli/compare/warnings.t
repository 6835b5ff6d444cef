# A comparison that cannot mean much says so, in the metric record's
# `warning` column and in one line on standard error per case and
# recording; a good one says nothing:
#  - a region of 2 cells (the ROI v 0.08:0.1, u -0.02:0.02 on the 2 cm
#    grid of frame.csv) is below the 8 cells threshold: few_cells;
#  - --register 0.02 on frame 2 of shifted.csv, whose blob lies 0.04 m
#    from the simulated one, finds its best shift on the edge of the
#    range (-0.02 m): register_edge; with --register 0.06 the optimum
#    (-0.04 m) lies inside and nothing is said of the edge;
#  - frame.csv read without --units is in raw counts: raw_counts;
#  - the good case: kPa, ROI v 0.08:0.2 (72 cells, 30 loaded by the
#    simulation): empty warning, quiet stderr.
fail() { echo "FAIL: $*"; exit 1; }
# col NAME FILE: column NAME of the metric records (CSV-quoted fields: the
# ROI with a u range holds a comma)
col() { python3 -c '
import csv, sys
k = None
for row in csv.reader(open(sys.argv[2])):
    if row and row[0] == "#metric": k = row[1:]
    elif row and row[0] == "metric": print(row[1:][k.index(sys.argv[1])])' "$1" "$2"; }
F="$CASE_DIR/frame.csv"; S="$CASE_DIR/lumbar.csv"

seat-compare --sensor "$F" --pitch 0.02 --units kPa --v0 0 --roi 0.08:0.1,-0.02:0.02 \
    --frames 1 -i "$S" > few.csv 2> few.err || fail "few: exit $?"
[ "$(col cells few.csv | sort -u)" = 2 ] || fail "few: cells $(col cells few.csv)"
col warning few.csv | grep -qv few_cells && fail "few: warning $(col warning few.csv)"
[ "$(grep -c 'warning: case .*few_cells' few.err)" = 2 ] || { cat few.err; fail "few: stderr"; }

seat-compare --sensor "$CASE_DIR/shifted.csv" --pitch 0.02 --units kPa --v0 0 \
    --roi 0:0.2 --frames 2 --register 0.02 -i "$S" > edge.csv 2> edge.err || fail "edge: exit $?"
[ "$(col shift_u_m edge.csv | sort -u)" = -0.02 ] || fail "edge: shift $(col shift_u_m edge.csv)"
col warning edge.csv | grep -qv register_edge && fail "edge: warning $(col warning edge.csv)"
grep -q 'register_edge' edge.err || fail "edge: stderr"
seat-compare --sensor "$CASE_DIR/shifted.csv" --pitch 0.02 --units kPa --v0 0 \
    --roi 0:0.2 --frames 2 --register 0.06 -i "$S" > inside.csv 2> inside.err || fail "inside: exit $?"
[ "$(col shift_u_m inside.csv | sort -u)" = -0.04 ] || fail "inside: shift"
col warning inside.csv | grep -q register_edge && fail "inside: register_edge"
grep -q 'register_edge' inside.err && fail "inside: stderr"

seat-compare --sensor "$F" --pitch 0.02 --v0 0 --roi 0.08:0.2 --frames 1 -i "$S" > raw.csv 2> raw.err || fail "raw: exit $?"
[ "$(col warning raw.csv | sort -u)" = raw_counts ] || fail "raw: warning $(col warning raw.csv)"
grep -q raw_counts raw.err || fail "raw: stderr"

seat-compare --sensor "$F" --pitch 0.02 --units kPa --v0 0 --roi 0.08:0.2 --frames 1 -i "$S" > good.csv 2> good.err || fail "good: exit $?"
[ "$(col cells good.csv | sort -u)" = 72 ] || fail "good: cells"
[ -z "$(col warning good.csv | tr -d '\n')" ] || fail "good: warning $(col warning good.csv)"
[ -s good.err ] && { cat good.err; fail "good: stderr not empty"; }
exit 0
