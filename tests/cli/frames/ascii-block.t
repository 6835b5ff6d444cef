# --ascii on a 64 x 64 frame, larger than the 40 x 48 view: drawn in blocks
# of 2 x 2 cells by block maximum, the factor said.  One hot cell (file
# row 11, column 21; 0-based 10, 20) must show: the block holding it is
# column 20 / 2 = 10 from the left and, rows counted from the bottom
# (63 - 10) / 2 = 26, map row 31 - 26 = 5 from the top.  Sampling one cell a
# block would miss it (an even column under a block centre on the odd one).
awk 'BEGIN{for (r = 0; r < 64; r++) {s = ""; for (c = 0; c < 64; c++)
     s = s (c ? "," : "") ((r == 10 && c == 20) ? 9 : 0); print s}}' > hot.csv
seat-frames --ascii --pitch 0.01 hot.csv > out || exit 1
fail=0
sed -n '3,34p' out > map
[ "$(wc -l < map)" -eq 32 ] && [ "$(awk '{print length($0)}' map | sort -u)" = 32 ] ||
    { echo "not a 32 x 32 map"; fail=1; }
[ "$(grep -c '@' map)" -eq 1 ] || { echo "hot cell shown $(grep -c '@' map) times"; fail=1; }
[ "$(sed -n 6p map | cut -c11)" = "@" ] || { echo "hot cell not at row 6, column 11:"; cat map; fail=1; }
[ "$(tr -d '.@\n' < map)" = "" ] || { echo "other shades"; fail=1; }
grep -q '^block maximum: each character is the largest of a block of 2 x 2 cells' out ||
    { echo "no factor line"; tail -3 out; fail=1; }
# a frame that fits draws one character a cell, no factor line
printf '0,1\n2,0\n' > small.csv
seat-frames --ascii --pitch 0.01 small.csv > out2 || exit 1
grep -q 'block maximum' out2 && { echo "factor line on a 2 x 2 frame"; fail=1; }
exit $fail
