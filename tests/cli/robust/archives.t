# Every stage program reads an archive as it reads a stream, and writes one
# when -o names FILE.h5 (DESIGN: an input with the HDF5 signature, an output
# named *.h5, is an archive).  Expected value: the same program's stream
# run; an archive run must give the same records (seat-convert back to a
# stream, `##` provenance aside), and seat-map the same maps.
. "$CASE_DIR/lib.inc"
records() { grep -v '^##' "$1"; }
seat-segment --recline 120,150 > s.csv && seat-convert -i s.csv -o s.h5 &&
    seat-forces -i s.csv > f.csv && seat-convert -i f.csv -o f.h5 &&
    seat-contact -i f.csv > c.csv && seat-convert -i c.csv -o c.h5 || exit 1
printf '1,2\n3,4\n' > mx.csv
# stage NAME ARGS...: run it on the stream and the archive, to a stream and
# to an archive; all four record sets must agree.
stage() {
    name=$1; in=$2; shift 2
    "$@" -i "$in.csv" > a.csv 2>/dev/null || { echo "FAIL: $name: stream run"; fails=$((fails + 1)); return; }
    "$@" -i "$in.h5" > b.csv 2>/dev/null || { echo "FAIL: $name -i $in.h5"; fails=$((fails + 1)); return; }
    rm -f o.h5
    "$@" -i "$in.h5" -o o.h5 2>/dev/null && seat-convert -i o.h5 > d.csv ||
        { echo "FAIL: $name -o o.h5"; fails=$((fails + 1)); return; }
    records a.csv > a.rec; records b.csv > b.rec; records d.csv > d.rec
    [ -s a.rec ] || { echo "FAIL: $name wrote no records"; fails=$((fails + 1)); }
    same_file a.rec b.rec
    same_file a.rec d.rec
}
stage seat-segment s seat-segment
stage seat-forces s seat-forces
stage seat-contact f seat-contact
stage seat-compare c seat-compare --pitch 0.01 --sensor mx.csv
# seat-map: its output is maps (ASCII, or an archive with /maps/pressure),
# the same from either input.
seat-map --ascii -i c.csv > a.txt && seat-map --ascii -i c.h5 > b.txt || {
    echo "FAIL: seat-map --ascii"; fails=$((fails + 1)); }
[ -s a.txt ] && same_file a.txt b.txt
seat-map -i c.csv -o a.h5 && seat-map -i c.h5 -o b.h5 || {
    echo "FAIL: seat-map -o"; fails=$((fails + 1)); }
seat-convert -i a.h5 | records /dev/stdin > a.rec
seat-convert -i b.h5 | records /dev/stdin > b.rec
same_file a.rec b.rec
records c.csv > c.rec
same_file c.rec a.rec
# the values, not where HDF5 put the objects (the command lines differ)
unref() { grep -v "^HDF5 \"" | sed "s/DATASET [0-9]*/DATASET/g"; }
if command -v h5dump >/dev/null; then
    h5dump -d /maps/pressure a.h5 | unref > a.map
    h5dump -d /maps/pressure b.h5 | unref > b.map
    grep -q DATA a.map || { echo "FAIL: no /maps/pressure"; fails=$((fails + 1)); }
    same_file a.map b.map
fi
finish
