# --via-pipes (the stage programs joined by pipes) and the in-process run
# write archives with the same records and maps.
. "$CASE_DIR/lib.inc"
need seat-pipeline seat-segment seat-forces seat-contact seat-convert h5dump
sweep="--posture normal,erected --recline 100:170:10 --tilt 0.3,0.5"
seat-pipeline $sweep -o in.h5 || fail "in-process exited $?"
seat-pipeline $sweep --via-pipes -o pipes.h5 || fail "--via-pipes exited $?"
same_archive in.h5 pipes.h5
# -n prints the same pipeline as a shell line; running it gives the same
line=$(seat-pipeline $sweep -n -o shell.h5) || fail "-n exited $?"
case $line in
seat-segment*'| seat-forces | seat-contact | seat-pipeline ingest -o shell.h5') ;;
*) fail "unexpected -n line: $line" ;;
esac
sh -c "$line" || fail "the -n line exited $?"
same_archive in.h5 shell.h5
# with a recorded frame to compare against: the same metric records
rec="$SEAT_DATASETS/recordings/sensomative_wheelchair/data/csv_files/user1_s1.csv"
if [ -f "$rec" ]; then
    cmp="--sensor $rec --sensor-layout $SEAT_DATASETS/sensors/sensomative-backrest.csv --roi 0.08:0.2"
    seat-pipeline --recline 120:150:10 $cmp -o sin.h5 || fail "--sensor in-process exited $?"
    seat-pipeline --recline 120:150:10 $cmp --via-pipes -o spipes.h5 || fail "--sensor --via-pipes exited $?"
    same_archive sin.h5 spipes.h5
    [ "$(grep -c '^metric,' sin.h5.rec)" = 4 ] || fail "expected one metric record per case"
fi
