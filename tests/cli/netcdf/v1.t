# Archives of format_version 1 (fixed-length strings, before the netCDF-4
# layout) still read back: v1-sample.h5.gz is tests/cli/convert/sample.csv
# as seat-convert wrote it then; it gives the same stream as the CSV.
fail() { echo "FAIL: $*"; exit 1; }
command -v seat-convert >/dev/null || { echo "skip: seat-convert not built"; exit 77; }
gzip -dc "$CASE_DIR/v1-sample.h5.gz" > v1.h5 || fail "gunzip"
seat-convert -i v1.h5 > got.csv || fail "reading a version 1 archive"
seat-convert -i "$TOP/tests/cli/convert/sample.csv" > want.csv
cmp want.csv got.csv || { diff want.csv got.csv | head; fail "version 1 reads back differently"; }
# and converted, it becomes a version 2 archive with the same records
seat-convert -i v1.h5 -o v2.h5 && seat-convert -i v2.h5 | cmp - want.csv ||
    fail "version 1 to version 2"
exit 0
