# lib.inc - helpers of the cluster recipe tests (sourced).
. "$CASE_DIR/../pipeline/lib.inc"
# block MARKER: the first ```sh block of docs/cluster.md after the line
# holding MARKER, as the reader of the page would copy it
block() {
    awk -v m="$1" 'index($0, m) { f = 1; next }
        f && /^```sh/ { g = 1; next }
        g && /^```/ { exit }
        g { print }' "$TOP/docs/cluster.md"
}
vmaps() { maps "$1" | grep -v 'DATASPACE'; }
# same_as_whole PARTS...: copied and virtual merges of the parts equal the
# one-process run of $SWEEP (records and maps, provenance aside)
same_as_whole() {
    seat-pipeline $SWEEP -q -o whole.h5 || fail "the one-process run exited $?"
    seat-pipeline merge -o copied.h5 "$@" || fail "merge exited $?"
    seat-pipeline merge --virtual -o virtual.h5 "$@" || fail "merge --virtual exited $?"
    same_archive whole.h5 copied.h5
    records virtual.h5 > virtual.rec
    cmp whole.h5.rec virtual.rec || fail "records of the virtual merge differ"
    vmaps whole.h5 > w.maps; vmaps virtual.h5 > v.maps
    [ -s w.maps ] && cmp w.maps v.maps || fail "maps of the virtual merge differ"
}
