# merge refuses (exit 65, naming them) a shard given twice, a copy of a
# shard, a missing shard with its case ids, overlapping shards of another
# split, shards of another sweep; a file that is not there is exit 66 and
# says so.  Nothing is left under the output name.
. "$CASE_DIR/lib.inc"
need seat-pipeline
S='--recline 90:180:10'
for k in 1 2 3; do seat-pipeline $S --shard $k/3 -o s$k.h5 || fail "shard $k"; done
# 10 cases in 3: c000001-3, c000004-6, c000007-10
refuse() { # refuse STATUS PATTERN ARGS...: merge must exit STATUS saying PATTERN
    want=$1 pat=$2; shift 2
    seat-pipeline merge -o m.h5 "$@" 2> err; st=$?
    [ $st = "$want" ] || { cat err; fail "merge $*: exit $st, want $want"; }
    grep -q -- "$pat" err || { cat err; fail "merge $*: no '$pat'"; }
    [ ! -e m.h5 ] || fail "merge $* left m.h5"
    ls -a | grep -q '\.tmp\.' && fail "merge $* left a temporary file"
    return 0
}
refuse 65 'shard 2/3 is missing (cases c000004 to c000006)' s1.h5 s3.h5
refuse 65 's1.h5 and s1.h5 are the same file' s1.h5 s1.h5 s2.h5 s3.h5
cp s2.h5 copy.h5
refuse 65 'shard 2/3 is given twice: ' s1.h5 s2.h5 copy.h5 s3.h5
seat-pipeline $S --shard 2/2 -o half2.h5 || fail "half 2"
refuse 65 'shard 2/2 of 10 cases against 1/3 of 10: they overlap' s1.h5 half2.h5 s2.h5 s3.h5
seat-pipeline $S --tilt 0.4 --shard 2/3 -o other2.h5 || fail "other sweep"
refuse 65 'not shards of one sweep: different sweep options' s1.h5 other2.h5 s3.h5
seat-pipeline $S -o whole.h5 || fail "whole run"
refuse 65 'whole.h5 is not a --shard part' s1.h5 whole.h5
refuse 66 '/nonexistent/part.h5: cannot open: No such file or directory' s1.h5 /nonexistent/part.h5
mkdir dir.h5
refuse 66 'dir.h5: a folder' s1.h5 dir.h5
printf 'not hdf5\n' > junk.h5
refuse 65 'junk.h5: not an HDF5 file' s1.h5 junk.h5
# archives without --shard: a case in two of them is named
seat-pipeline --recline 90:120:10 -o a.h5 && seat-pipeline --recline 90:120:10 -o b.h5 || fail "a, b"
refuse 65 'case c000001 is in a.h5 and in b.h5' a.h5 b.h5
# and the good merge still works, in any order
seat-pipeline merge -o m.h5 s3.h5 s1.h5 s2.h5 || fail "merge of the three exited $?"
same_archive whole.h5 m.h5
