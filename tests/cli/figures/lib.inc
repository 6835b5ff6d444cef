# Helpers of the figures group.  Every figure goes through one gnuplot
# runner (formats/gnuplot.c); these check what reaches the disk.
command -v gnuplot >/dev/null || { echo "skip: no gnuplot"; exit 77; }
fail() { echo "FAIL: $*"; exit 1; }
# A complete PNG: the 8-byte signature first and the IEND chunk last.  The
# IEND chunk is always the same 12 bytes (length 0, "IEND", CRC ae426082,
# PNG specification section 11.2.5), so a cut file cannot end with it.
png_ok() {
    [ "$(od -An -tx1 -N8 "$1" | tr -d ' \n')" = 89504e470d0a1a0a ] &&
    [ "$(tail -c 12 "$1" | od -An -tx1 | tr -d ' \n')" = 0000000049454e44ae426082 ]
}
# The ellipse stream of tests/cli/map with case m1's id (and posture when a
# second argument is given) replaced; the text is written as one CSV field
# (quoted, quotes doubled), so quotes and newlines reach seat-map as data.
hostile_stream() {
    awk -v id="$1" -v post="${2-normal}" -F, 'BEGIN { OFS = ","
            q = "\""; gsub(q, q q, id); id = q id q; gsub(q, q q, post); post = q post q }
        $2 == "m1" && ($1 == "case" || $1 == "ellipse") { $2 = id }
        $1 == "case" && $2 == id { $3 = post }
        { print }' "$TOP/tests/cli/map/ellipses.csv"
}
# No temporary file anywhere we look: beside the outputs or in TMPDIR.
no_temporaries() {
    for d in "$@"; do
        left=$(ls -A "$d" | grep -e '\.tmp\.' -e '^seat-figure\.')
        [ -z "$left" ] || fail "left in $d: $left"
    done
}
