# The repository stands alone: no file of it (code, tests, Makefile, README,
# docs, datasets, comments) reads or names a folder beside the clone that a
# user who clones seatsim does not have (the development machine's shared
# folder), nor the variable that used to point there.  The patterns are
# built from pieces so that this file does not name them itself.
p1='\.\./'shared
p2=/work/'shared'
p3='\$'SHARED
hits=$(cd "$TOP" && grep -rnIE "$p1|$p2|$p3" \
    --exclude-dir=.git --exclude-dir=build --exclude-dir=build-asan \
    --exclude-dir=bin --exclude-dir=results . | head -n 20)
[ -z "$hits" ] || { echo "$hits"; echo "files above name a folder outside the repository"; exit 1; }
# and the bundled recordings the tests and make run read are there
for f in sensomative_wheelchair/data/csv_files/user1_s1.csv \
         sensomative_wheelchair/data/csv_files/user3_s1.csv \
         pressuRe_exports/inst/extdata/iscan_test.csv \
         pressuRe_exports/inst/extdata/xsensor_data.csv \
         pressuRe_exports/inst/extdata/pliance_test.asc \
         popu_bed/preview_data/tactilus_data/4/supine1_0.json \
         popu_bed/preview_data/sensomatt_data/4/supine1_0.json; do
    [ -s "$SEAT_DATASETS/recordings/$f" ] || { echo "missing datasets/recordings/$f"; exit 1; }
done
for d in sensomative_wheelchair pressuRe_exports popu_bed; do
    [ -s "$SEAT_DATASETS/recordings/$d/LICENSE" ] && [ -s "$SEAT_DATASETS/recordings/$d/README.md" ] ||
        { echo "datasets/recordings/$d: no LICENSE or README.md"; exit 1; }
done
[ -s "$TOP/LICENSE" ] && grep -q 'MIT License' "$TOP/LICENSE" || { echo "no MIT LICENSE"; exit 1; }
exit 0
