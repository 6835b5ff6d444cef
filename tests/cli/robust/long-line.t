# Issue 18 item 6: an endless line (/dev/zero) or a 10 MB line is refused
# while it is read, by every reader, with FILE:LINE, exit 65, and memory
# bounded (the 1 GB ulimit of lib.inc turns a regression into a failure).
. "$CASE_DIR/lib.inc"
seat-segment > seg.csv && seat-forces -i seg.csv > frc.csv || exit 1
# A 10 MB line after a valid header line: the limit counts from line 2.
{ echo '##ok'; head -c 10000000 /dev/zero | tr '\0' 'x'; echo; } > big.csv
msg='line longer than 262144 bytes'
for z in /dev/zero big.csv; do
    l=1; [ $z = big.csv ] && l=2
    expect 65 "^seat-forces: $z:$l: $msg" o.csv seat-forces -i $z -o o.csv
    expect 65 "^seat-contact: $z:$l: $msg" o.csv \
        seat-contact --seat $z -i frc.csv -o o.csv
    expect 65 "^seat-contact: $z:$l: $msg" o.csv \
        seat-contact --seat-material $z -i frc.csv -o o.csv
    expect 65 "^seat-contact: $z:$l: $msg" o.csv \
        seat-contact --surface-points $z -i frc.csv -o o.csv
    expect 65 "^seat-map: $z:$l: $msg" o.h5 seat-map -i $z -o o.h5
    expect 65 "^seat-material: $z:$l: $msg" o.csv \
        seat-material --data $z -o o.csv
    expect 65 "^seat-frames: $z:$l: $msg" - seat-frames --pitch 0.01 $z
    expect 65 "^seat-compare: $z:$l: $msg" - \
        seat-compare --pitch 0.01 --sensor $z -i frc.csv
    expect 65 "^seat-pipeline: $z:$l: $msg" o.h5 \
        seat-pipeline ingest -i $z -o o.h5
    expect 65 "^seat-convert: $z:$l: $msg" o.h5 seat-convert -i $z -o o.h5
done
finish
