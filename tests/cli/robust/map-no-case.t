# Issue 18 item 11: seat-map --case ID for an id the stream does not hold
# is a data error (exit 65, "no case 'ID' in the stream"), with --ascii, -o
# and --png alike, and leaves no output file.
. "$CASE_DIR/lib.inc"
seat-segment --recline 120,150 | seat-forces | seat-contact > c.csv || exit 1
m="^seat-map: c.csv: no case 'nosuch' in the stream \(--case\)$"
expect 65 "$m" - seat-map --ascii --case nosuch -i c.csv
[ -s out.txt ] && { echo "FAIL: --ascii printed a map"; fails=$((fails + 1)); }
expect 65 "$m" o.h5 seat-map --case nosuch -i c.csv -o o.h5
# an id that is there still draws
seat-map --ascii --case c000002 -i c.csv > one.txt || fails=$((fails + 1))
grep -q '^case c000002' one.txt || { echo "FAIL: c000002 not drawn"; fails=$((fails + 1)); }
grep -q '^case c000001' one.txt && { echo "FAIL: c000001 drawn"; fails=$((fails + 1)); }
finish
