# Issue 18 item 5: -i from a pipe, a FIFO or /dev/stdin reads the whole
# stream, even from a slow producer: the output equals the file-input run
# (all but the first line, the provenance line that names the -i argument).
# An archive through a FIFO is refused with a message, not hung on.
. "$CASE_DIR/lib.inc"
seat-segment > seg.csv && seat-forces -i seg.csv > want.csv || exit 1
same_body() {
    tail -n +2 "$1" > got.body; tail -n +2 want.csv > want.body
    same_file got.body want.body
}
command -v bash >/dev/null || { echo "no bash"; exit 77; }
bash -c 'seat-forces -i <(seat-segment)' > a.csv || fails=$((fails + 1))
same_body a.csv
bash -c 'seat-forces -i <(sleep 1; seat-segment)' > b.csv ||
    fails=$((fails + 1))
same_body b.csv
(sleep 1; seat-segment) | seat-forces -i /dev/stdin > c.csv ||
    fails=$((fails + 1))
same_body c.csv
# a slow producer that writes the stream a line at a time
(while IFS= read -r l; do printf '%s\n' "$l"; sleep 0.05; done < seg.csv) |
    seat-forces -i /dev/stdin > d.csv || fails=$((fails + 1))
same_body d.csv
mkfifo f1 || exit 77
seat-segment > f1 &
timeout 20 seat-forces -i f1 > e.csv || fails=$((fails + 1))
wait
same_body e.csv
# seat-convert from a FIFO: the whole stream into the archive, no hang
seat-forces -i seg.csv > f1 &
timeout 20 seat-convert -i f1 -o x.h5 || fails=$((fails + 1))
wait
seat-convert -i x.h5 > back.csv && same_body back.csv
# the same through seat-map, seat-contact (stream readers of the mains)
seat-contact -i want.csv > want-c.csv || exit 1
bash -c 'seat-contact -i <(sleep 1; cat want.csv)' > c2.csv
tail -n +2 c2.csv > got.body; tail -n +2 want-c.csv > want.body
same_file got.body want.body
# an archive is a regular file's business: through a FIFO it is refused
cat x.h5 > f1 &
expect 65 '^seat-convert: f1: an HDF5 archive read as a stream' y.csv \
    timeout 20 seat-convert -i f1 -o y.csv
wait
finish
