# --show draws the region of interest around exactly the cells the figures
# count.  A 10 x 12 frame of 2 cm cells, its bottom at v = 0 and centred on
# the mid-line: cell centres at u = -0.09 + 0.02 i, v = 0.01 + 0.02 j.  The
# ROI v 0.055:0.145, u -0.045:0.035 holds the centres of rows j = 3..6 and
# columns i = 3..6: 16 cells.  The metric record must count 16, and the box
# on the measured map must hold 16 characters (one a cell: the frame fits).
seat-segment | seat-forces | seat-contact > stream.csv || exit 1
awk 'BEGIN{for (r = 0; r < 12; r++) {s = ""; for (c = 0; c < 10; c++)
     s = s (c ? "," : "") (r + c + 1); print s}}' > mat.csv
seat-compare --sensor mat.csv --pitch 0.02 --v0 0 --roi 0.055:0.145,-0.045:0.035 \
    --show stream.csv > out.csv 2> show.txt || { cat show.txt; exit 1; }
fail=0
# (the roi column holds a comma, quoted: read by python's csv module)
cells=$(python3 -c 'import csv, sys
rows = [r for r in csv.reader(open(sys.argv[1])) if r]
head = [r for r in rows if r[0] == "#metric"][0]
print([r for r in rows if r[0] == "metric"][0][head.index("cells")])' out.csv)
[ "$cells" = 16 ] || { echo "metric cells $cells, not 16"; fail=1; }
# the measured map is the second of each line; inside the box its rows read
# |....| : count the characters between the bars of the last pair
boxed=$(awk '/\|/{n = split($0, p, "|"); s = p[n - 1]; gsub(/ /, "", s); t += length(s)} END{print t}' show.txt)
[ "$boxed" = 16 ] || { echo "box holds $boxed characters, not 16"; cat show.txt; fail=1; }
rows=$(grep -c '|.*|.*|.*|' show.txt)
[ "$rows" = 4 ] || { echo "box spans $rows rows, not 4"; cat show.txt; fail=1; }
grep -q 'the box holds the 16 cells the figures count, and no other' show.txt ||
    { echo "no ROI line"; fail=1; }
exit $fail
