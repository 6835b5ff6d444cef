# A full disk never leaves a truncated or empty figure under its name, nor a
# temporary file: exit 74 and a message, and a figure already there is kept.
#  - a file-size limit (ulimit -f, SIGXFSZ ignored so writes fail with
#    EFBIG) cuts the PNG gnuplot writes in the temporary folder: gnuplot
#    exits 0, the completeness check refuses it;
#  - where a tmpfs can be mounted (root): a full folder for the final name,
#    a full TMPDIR, and the paper job's figures folder filling up half way.
. "$CASE_DIR/lib.inc"
trap '' XFSZ
cp "$SEAT_DATASETS/materials/foam-example-data.csv" foam.csv
ellipses=$TOP/tests/cli/map/ellipses.csv
mkdir tmp
export TMPDIR=$PWD/tmp

# 1. gnuplot's PNG cut at 15 kB (dash counts ulimit -f in 512-byte blocks,
#    bash in 1024: either is below the figures' 28-60 kB and above the data)
echo old > m.png
(ulimit -f 30; seat-material --data foam.csv --png m.png > /dev/null 2>err); st=$?
[ $st = 74 ] || fail "seat-material under ulimit: exit $st: $(cat err)"
grep -q 'm.png: the figure gnuplot wrote is incomplete' err || fail "message: $(cat err)"
[ "$(cat m.png)" = old ] || fail "the old m.png was not kept"
(ulimit -f 30; seat-map --nu 10 --nv 20 --png s.png -i "$ellipses" 2>err); st=$?
[ $st = 74 ] || fail "seat-map under ulimit: exit $st: $(cat err)"
grep -q 'incomplete' err || fail "message: $(cat err)"
[ ! -e s.png ] || fail "s.png exists"
no_temporaries . tmp
[ -z "$(ls -A tmp)" ] || fail "left in TMPDIR: $(ls -A tmp)"

# 2. a full tmpfs
mkdir small
mount -t tmpfs -o size=64k tmpfs small 2>/dev/null || { echo "no tmpfs: the ulimit part passed"; exit 0; }
trap 'umount small 2>/dev/null' EXIT
# a folder with 8 kB free for a 28 kB figure
dd if=/dev/zero of=small/fill bs=1024 count=56 2>/dev/null
seat-map --png small/x.png -i "$ellipses" 2>err; st=$?
[ $st = 74 ] || fail "full folder: exit $st: $(cat err)"
grep -q 'x.png' err || fail "message: $(cat err)"
[ "$(ls -A small)" = fill ] || fail "left in the full folder: $(ls -A small)"
# a full TMPDIR: the data file cannot be written
TMPDIR=$PWD/small seat-map --png y.png -i "$ellipses" 2>err; st=$?
[ $st = 74 ] || fail "full TMPDIR: exit $st: $(cat err)"
grep -q 'temporary' err || fail "message: $(cat err)"
[ ! -e y.png ] && [ "$(ls -A small)" = fill ] || fail "left: $(ls -A . small)"
rm small/fill

# 3. the paper job: the figures folder fills up while its figures and
#    their data are written; what is there is complete (the same bytes as
#    a run with room), nothing partial
seat-pipeline paper --sensor-root /nonexistent -o ref.h5 --figures ref > /dev/null 2>&1 ||
    fail "paper with room failed"
seat-pipeline paper --sensor-root /nonexistent -o p.h5 --figures small > /dev/null 2>err; st=$?
[ $st = 74 ] || fail "paper, full figures folder: exit $st: $(cat err)"
[ -s err ] || fail "no message"
n=0
for f in small/*.png small/data/*; do
    [ -e "$f" ] || continue
    n=$((n + 1))
    cmp -s "$f" "ref/${f#small/}" || fail "$f is not the complete file"
done
[ $n -ge 1 ] || fail "nothing written at all: the test did not reach the figures"
no_temporaries small small/data tmp
[ -z "$(ls -A tmp)" ] || fail "left in TMPDIR: $(ls -A tmp)"
exit 0
