# The examples of README.md (sweep, via pipes, the shard loop
# and merge, ingest), with the documented sweep made smaller where it is big.
. "$CASE_DIR/lib.inc"
need seat-pipeline seat-segment seat-forces seat-contact seat-convert h5dump
seat-pipeline --posture normal,erected --recline 90:180:5 --tilt 0.3,0.5 -o sweep.h5 || fail "sweep exited $?"
[ "$(records sweep.h5 | grep -c '^case,')" = 76 ] || fail "2 x 19 x 2 cases expected"
seat-pipeline --posture normal,erected --recline 90:180:5 --via-pipes -o pipes.h5 || fail "--via-pipes exited $?"
S='--body paper,male-p95 --posture normal,erected --recline 90:180:10 --tilt 0.1:0.9:0.4'
for k in 1 2 3 4; do seat-pipeline $S --shard $k/4 -o part-$k.h5 || fail "shard $k"; done
seat-pipeline merge -o merged.h5 part-*.h5 || fail "merge exited $?"
seat-pipeline merge --virtual -o sweep-virtual.h5 part-*.h5 || fail "merge --virtual exited $?"
seat-pipeline $S -o whole.h5 || fail "whole exited $?"
same_archive whole.h5 merged.h5
records sweep-virtual.h5 | cmp - whole.h5.rec || fail "the virtual merge differs"
seat-segment --recline 120:150:10 | seat-forces | seat-contact > stream.csv || fail "stages"
seat-pipeline ingest -i stream.csv -o ingested.h5 || fail "ingest exited $?"
seat-pipeline --recline 120:150:10 -o direct.h5 || fail "direct exited $?"
same_archive direct.h5 ingested.h5
