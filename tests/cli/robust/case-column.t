# Issue 18 item 8: a record's `case` column must be the id of the case
# record it follows, and a case id appears once per stream.  Both are fatal
# data errors (exit 65, FILE:LINE of the offending record, no output file)
# in every program that reads a stream.
. "$CASE_DIR/lib.inc"
seat-segment --recline 120,150 > s.csv && seat-forces -i s.csv > f.csv &&
    seat-contact -i f.csv > c.csv || exit 1
# swap the seg-7 segment records of the two cases
swap() {
    awk -v kind="$1" '
        $0 ~ "^" kind ",c000001,7," { a = $0; na = NR }
        $0 ~ "^" kind ",c000002,7," { b = $0; nb = NR }
        { line[NR] = $0 }
        END { line[na] = b; line[nb] = a
              for (i = 1; i <= NR; i++) print line[i] }' "$2"
}
swap segment s.csv > sw.csv
n=$(grep -n '^segment,c000002,7,' sw.csv | cut -d: -f1)
[ -n "$n" ] && [ "$n" -lt "$(grep -n '^case,c000002' sw.csv | cut -d: -f1)" ] ||
    { echo "swap did not happen"; exit 1; }
m="^seat-[a-z]+: sw.csv:$n: segment record of case 'c000002' follows case 'c000001'"
expect 65 "$m" o.csv seat-forces -i sw.csv -o o.csv
expect 65 "$m" o.h5 seat-convert -i sw.csv -o o.h5
expect 65 "$m" o.h5 seat-pipeline ingest -i sw.csv -o o.h5 --no-maps
swap force f.csv > sw.csv
n=$(grep -n '^force,c000002,7,' sw.csv | cut -d: -f1)
m="^seat-contact: sw.csv:$n: force record of case 'c000002' follows case 'c000001'"
expect 65 "$m" o.csv seat-contact -i sw.csv -o o.csv
swap ellipse c.csv > sw.csv
n=$(grep -n '^ellipse,c000002,7,' sw.csv | head -n 1 | cut -d: -f1)
m="^seat-map: sw.csv:$n: ellipse record of case 'c000002' follows case 'c000001'"
expect 65 "$m" o.h5 seat-map -i sw.csv -o o.h5
expect 65 "$m" - seat-map --ascii -i sw.csv
printf '1,2\n3,4\n' > mx.csv
# (seat-compare -o is not atomic yet: the `outputs` helper's part of item 7)
expect 65 "^seat-compare: sw.csv:$n: ellipse record of case 'c000002'" - \
    seat-compare --pitch 0.01 --sensor mx.csv -i sw.csv
# a repeated case id: the second case record is refused where it stands
{ cat s.csv; grep -v '^#\|^##' s.csv | sed -n '/^case,c000001/,/^case,c000002/p' |
    grep -v '^case,c000002'; } > rep.csv
n=$(grep -n '^case,c000001' rep.csv | sed -n 2p | cut -d: -f1)
m="^seat-[a-z]+: rep.csv:$n: case id 'c000001' repeats an earlier case's id"
expect 65 "$m" o.csv seat-forces -i rep.csv -o o.csv
expect 65 "$m" o.h5 seat-convert -i rep.csv -o o.h5
expect 65 "$m" o.h5 seat-pipeline ingest -i rep.csv -o o.h5 --no-maps
seat-forces -i s.csv > f.csv
{ cat f.csv; grep -v '^#\|^##' f.csv | sed -n '/^case,c000002/,$p'; } > rep.csv
n=$(grep -n '^case,c000002' rep.csv | sed -n 2p | cut -d: -f1)
expect 65 "^seat-contact: rep.csv:$n: case id 'c000002' repeats" o.csv \
    seat-contact -i rep.csv -o o.csv
finish
