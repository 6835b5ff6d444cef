# seat-tui -i ARCHIVE.h5 shows the recorded frame an archive holds: the
# --dump screen equals the one for the same frame read from the sensor
# file (frame 3, the one seat-pipeline --sensor keeps), but for the frame
# counter "(1/1)" against "(3/3)".
awk -f "$CASE_DIR/../compare/mat-tekscan.awk" > mat.csv
fail() { echo "FAIL: $*"; exit 1; }
seat-pipeline --recline 130 --sensor mat.csv -o run.h5 || fail "pipeline exited $?"
seat-tui --dump --size 100x30 --recline 130 -i run.h5 > a.txt || fail "-i exited $?"
seat-tui --dump --size 100x30 --recline 130 --sensor mat.csv --frame 3 > b.txt || fail "--sensor exited $?"
grep -q 'sensor frame 3 (1/1)' a.txt || { cat a.txt; fail "no archived frame 3 on the screen"; }
grep -q 'sensor frame 3 (3/3)' b.txt || fail "frame 3 of the file not shown"
sed 's|([0-9]*/[0-9]*)||' a.txt > a2; sed 's|([0-9]*/[0-9]*)||' b.txt > b2
cmp a2 b2 || { diff a2 b2; fail "screens differ"; }
grep -q 'raw' a.txt || fail "no raw sensor figures"
# -i with a sensor export, or a file that is not there
seat-tui --dump -i mat.csv 2>/dev/null; [ $? = 64 ] || fail "-i mat.csv: want 64"
seat-tui --dump -i nosuch.h5 2>/dev/null; [ $? = 66 ] || fail "-i nosuch.h5: want 66"
exit 0
