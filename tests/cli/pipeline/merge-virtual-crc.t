# The text of a virtual merge is checked as the archive's own: merge
# --virtual refuses a shard whose text no longer matches its text_crc32
# (exit 65), and a shard damaged after the merge is caught when the merge
# is read (the merge's text_crc32 sums the shards' text as merged).
. "$CASE_DIR/lib.inc"
need seat-pipeline seat-convert
. "$TOP/tests/tools/python.inc"
py=$(python_with h5py) || { echo "skip: python3 h5py not installed"; exit 77; }
S='--recline 90:180:10'
for k in 1 2; do seat-pipeline $S --shard $k/2 -o s$k.h5 || fail "shard $k"; done
cp s2.h5 bad.h5
# same length, other text: only the checksum can tell
damage() { "$py" -c 'import h5py, sys
f = h5py.File(sys.argv[1], "r+"); d = f["records/case/id"]
d[0] = "x" * len(d.asstr()[0]); f.close()' "$1" || fail "cannot damage $1"; }
damage bad.h5
seat-pipeline merge --virtual -o refused.h5 s1.h5 bad.h5 2>err; st=$?
[ $st = 65 ] || { cat err; fail "merge of a damaged shard exited $st, want 65"; }
grep -q 'bad.h5.*checksum mismatch' err || { cat err; fail "no message naming the shard"; }
[ ! -e refused.h5 ] || fail "refused.h5 written"
seat-pipeline merge --virtual -o v.h5 s1.h5 s2.h5 || fail "merge --virtual exited $?"
seat-convert -i v.h5 > /dev/null || fail "the merge does not read back"
damage s2.h5
seat-convert -i v.h5 > /dev/null 2>err && fail "a shard damaged after the merge was read"
grep -q 'records/case/id: checksum mismatch' err || { cat err; fail "no checksum message"; }
exit 0
