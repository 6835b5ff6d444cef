# lib.inc - helpers for the pipeline .t cases (sourced, not a case itself).
# records A.h5: the archive's records as a stream, without `##` provenance
# lines (they name the program and its arguments, which differ by design).
records() { seat-convert -i "$1" | grep -v '^##'; }
# maps A.h5: the maps and their case ids as h5dump prints them, without the
# first line (it names the file) and the file addresses in the dimension
# scales' references (DIMENSION_LIST, REFERENCE_LIST).
maps() { h5dump -d /maps/pressure -d /maps/case "$1" | sed 1d |
         sed -E 's/DATASET [0-9]+ "/DATASET "/g'; }
fail() { echo "FAIL: $*"; exit 1; }
need() {
    for p in "$@"; do
        command -v "$p" >/dev/null 2>&1 || { echo "skip: $p is not built"; exit 77; }
    done
}
# same_archive A.h5 B.h5: records and maps identical
same_archive() {
    records "$1" > "$1.rec" || fail "seat-convert -i $1"
    records "$2" > "$2.rec" || fail "seat-convert -i $2"
    [ -s "$1.rec" ] || fail "$1 holds no records"
    cmp "$1.rec" "$2.rec" || { diff "$1.rec" "$2.rec" | head -n 10; fail "records of $1 and $2 differ"; }
    maps "$1" > "$1.maps" 2>&1
    maps "$2" > "$2.maps" 2>&1
    cmp "$1.maps" "$2.maps" || { diff "$1.maps" "$2.maps" | head -n 10; fail "maps of $1 and $2 differ"; }
}
