# Done when: seat-segment --tilt 0.3 | seat-forces | seat-contact |
# seat-compare --sensor FILE --roi 0.08:0.2 --show works on each supported
# format: a metric record for the case, a map with the ROI outlined on
# stderr, exit 0.  Tekscan and XSENSOR mats are placed by default (centred
# on the ROI); the Sensomative layout places itself; the matrix frame by
# --v0 0.05; the PoPu JSON map (in-bed, given a 1 cm pitch) by default.
[ -d "$SEAT_DATASETS/recordings" ] || { echo "no \$SEAT_DATASETS/recordings"; exit 1; }
seat-segment --tilt 0.3 | seat-forces | seat-contact > case.csv || { echo "upstream stages failed"; exit 1; }
grep -q '^ellipse' case.csv || { echo "no ellipse records upstream"; exit 1; }
X="$SEAT_DATASETS/recordings/pressuRe_exports/inst/extdata"
W="$SEAT_DATASETS/recordings/sensomative_wheelchair/data/csv_files"
check() {
    name=$1; shift
    seat-compare --roi 0.08:0.2 --show "$@" < case.csv > out.csv 2> show.txt || { echo "$name: status $?"; cat show.txt | head; exit 1; }
    [ "$(grep -c '^metric' out.csv)" -ge 1 ] || { echo "$name: no metric"; exit 1; }
    grep -q '^ *+-' show.txt || { echo "$name: no ROI outline"; exit 1; }
    grep -q '^simulated' show.txt || { echo "$name: no map titles"; exit 1; }
}
check tekscan --sensor "$X/iscan_test.csv" --frames 100
check xsensor --sensor "$X/xsensor_data.csv" --frames 1500
check discrete --sensor "$W/user1_s1.csv" --layout "$TOP/datasets/sensors/sensomative-backrest.csv" --frames 1:5
check matrix --sensor "$CASE_DIR/frame.csv" --pitch 0.02 --v0 0.05
check json --sensor "$SEAT_DATASETS/recordings/popu_bed/preview_data/tactilus_data/4/supine1_0.json" --pitch 0.01 --frames 3
# --mean over a range gives one metric per case, labelled
seat-compare --sensor "$X/iscan_test.csv" --frames 1:50 --mean < case.csv | grep '^metric' > m.csv
[ "$(wc -l < m.csv)" -eq 1 ] && grep -q 'mean 1:50' m.csv || { echo "--mean"; exit 1; }
