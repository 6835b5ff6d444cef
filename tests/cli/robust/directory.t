# Issue 18 item 11: a directory given for -i or any file option exits 66
# with "NAME: is a directory", in every program, and writes no output.
. "$CASE_DIR/lib.inc"
mkdir d; printf "1,2\n3,4\n" > mx.csv
seat-segment > seg.csv && seat-forces -i seg.csv > frc.csv || exit 1
m='^seat-[a-z]+: (\./)?d: is a directory$'
expect 66 "$m" o.csv seat-segment -i d -o o.csv
expect 66 "$m" o.csv seat-forces -i d -o o.csv
expect 66 "$m" o.csv seat-contact -i d -o o.csv
expect 66 "$m" o.csv seat-contact --seat-material d -i frc.csv -o o.csv
expect 66 "$m" o.csv seat-contact --surface-points d -i frc.csv -o o.csv
expect 66 "$m" o.csv seat-contact --seat ./d -i frc.csv -o o.csv
expect 66 "$m" o.h5 seat-map -i d -o o.h5
expect 66 "$m" o.h5 seat-convert -i d -o o.h5
expect 66 "$m" o.csv seat-material --data d -o o.csv
expect 66 "$m" - seat-frames --pitch 0.01 d
expect 66 "$m" - seat-compare --pitch 0.01 --sensor d -i frc.csv
expect 66 "$m" - seat-compare --pitch 0.01 --sensor mx.csv -i d
expect 66 "$m" o.h5 seat-pipeline ingest -i d -o o.h5
expect 66 "$m" o.h5 seat-pipeline -i d -o o.h5
finish
