# merge carries /sensor: three shards run with --sensor, merged, equal the
# whole run in records (frame, sensel and metric records included), maps
# and the recorded frame, which is there once (every shard holds it).
. "$CASE_DIR/lib.inc"
need seat-pipeline seat-convert h5dump
awk -f "$CASE_DIR/../compare/mat-tekscan.awk" > mat.csv
S='--recline 100:160:10 --sensor mat.csv'
seat-pipeline $S -o whole.h5 || fail "whole run exited $?"
for k in 1 2 3; do seat-pipeline $S --shard $k/3 -o s$k.h5 || fail "shard $k"; done
seat-pipeline merge -o merged.h5 s2.h5 s3.h5 s1.h5 || fail "merge exited $?"
same_archive whole.h5 merged.h5
[ "$(records merged.h5 | grep -c '^metric,')" = 7 ] || fail "7 metric records expected"
# object references (dimension lists) name their target by its address in
# the file, which differs between files: compared by name only
sensor() { h5dump -d /sensor/mat.csv/frames -d /sensor/mat.csv/frame "$1" | sed -e 1d -e 's/DATASET [0-9]* "/DATASET "/'; }
sensor whole.h5 > w.txt; sensor merged.h5 > m.txt
grep -q 'DATASPACE  SIMPLE { ( 1, 24, 16 )' m.txt || { head -20 m.txt; fail "one 24 x 16 frame expected in the merge"; }
cmp w.txt m.txt || { diff w.txt m.txt | head; fail "/sensor differs"; }
