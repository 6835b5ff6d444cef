# seat-compare --sensor ARCHIVE.h5 compares with the frame the archive
# holds in /sensor.  seat-pipeline --sensor keeps the frame of the file with
# the largest total (frame 3 of the generated mat), so the metric records
# must be those of --sensor mat.csv --frames 3, field for field.
awk -f "$CASE_DIR/mat-tekscan.awk" > mat.csv
fail() { echo "FAIL: $*"; exit 1; }
seat-pipeline --recline 120:150:10 --sensor mat.csv -o run.h5 || fail "pipeline exited $?"
seat-segment --recline 120:150:10 | seat-forces | seat-contact > stream.csv || fail "stages"
seat-compare --sensor mat.csv --frames 3 stream.csv | grep -v '^##' > file.out || fail "compare with the file"
seat-compare --sensor run.h5 stream.csv | grep -v '^##' > archive.out || fail "compare with the archive exited $?"
[ "$(grep -c '^metric,' file.out)" = 4 ] || fail "4 metric records expected"
# field for field, apart from the `sensor` column, which names the file read
blank_sensor() {
    awk -F, -v OFS=, '/^#metric,/ {for (i = 1; i <= NF; i++) if ($i == "sensor") c = i}
        /^metric,/ && c {$c = ""} {print}' "$1"
}
blank_sensor file.out > file.cmp; blank_sensor archive.out > archive.cmp
grep -q '^#metric,.*,sensor' file.out || fail "no sensor column in the metric header"
cmp file.cmp archive.cmp || { diff file.cmp archive.cmp | head; fail "metric records differ"; }
# an archive without /sensor: a clear message, exit 65
seat-pipeline --recline 120 -o bare.h5 || fail "bare run"
seat-compare --sensor bare.h5 stream.csv > /dev/null 2> err; st=$?
[ $st = 65 ] || fail "archive without frames: exit $st, want 65"
grep -q 'bare.h5: no recorded frames' err || { cat err; fail "message"; }
# seat-frames reads the archive's frame too: the same figures as frame 3
seat-frames mat.csv | grep '^frame,3,' | cut -d, -f7- > f1
seat-frames run.h5 | grep '^frame,3,' | cut -d, -f7- > f2
[ -s f1 ] && cmp f1 f2 || fail "seat-frames of the archive differs"
exit 0
