# A full disk, wherever it strikes: every archive writer exits 74 with a
# message, leaves nothing under the final name and no temporary file, and
# does not crash in HDF5's exit handler (issue 18, item 2).  A small tmpfs
# (needs root; skipped where mount is refused) at several sizes, so the
# disk fills in the middle of the data, at the dimension scales, or at the
# final close; and `ulimit -f` with SIGXFSZ ignored (no root needed).
fail() { echo "FAIL: $*"; exit 1; }
# (Under make asan, what HDF5 keeps on its failure paths is left out of
# LeakSanitizer's report by tests/tools/lsan.supp; other leaks still fail.)
for p in seat-convert seat-segment seat-forces seat-contact seat-map seat-pipeline; do
    command -v $p >/dev/null || { echo "skip: $p is not built"; exit 77; }
done
seat-pipeline --posture normal,erected --recline 90:180:2 --no-maps -o big.h5 ||
    fail "making the input"
seat-convert -i big.h5 > big.csv || fail "big.csv"
seat-segment --recline 90:180:10 | seat-forces | seat-contact > ell.csv

# check ST FOLDER ERRFILE WHAT: exit 74, a message, FOLDER empty; or exit 0
# and a complete archive (when it fitted)
check() {
    if [ "$1" = 0 ]; then
        [ -f "$2/x.h5" ] || fail "$4: exit 0 without x.h5"
        [ "$(ls -A "$2")" = x.h5 ] || fail "$4: left $(ls -A "$2")"
        seat-convert -i "$2/x.h5" > /dev/null || fail "$4: x.h5 unreadable"
        return
    fi
    [ "$1" = 74 ] || { cat "$3"; fail "$4: exit $1, want 74 (or 0)"; }
    [ -s "$3" ] || fail "$4: exit 74 without a message"
    [ -z "$(ls -A "$2")" ] || fail "$4: left in the full folder: $(ls -A "$2")"
}

mkdir small
if mount -t tmpfs -o size=64k tmpfs small 2>/dev/null; then
    trap 'umount small 2>/dev/null' EXIT
    umount small
    full=0
    for kb in 24 48 96 160 256 400; do
        mount -t tmpfs -o size=${kb}k tmpfs small || fail "mount ${kb}k"
        seat-convert -i big.csv -o small/x.h5 2>err; st=$?
        check $st small err "seat-convert (${kb}k)"; [ $st = 74 ] && full=$((full + 1))
        rm -f small/*
        seat-forces -i big.csv -o small/x.h5 2>err 
        check $? small err "seat-forces -o (${kb}k)"; rm -f small/*
        seat-map -i ell.csv -o small/x.h5 2>err
        check $? small err "seat-map -o (${kb}k)"; rm -f small/*
        seat-pipeline --posture normal,erected --recline 90:180:4 -q -o small/x.h5 2>err
        check $? small err "seat-pipeline sweep (${kb}k)"; rm -f small/*
        seat-pipeline --recline 90:180:30 --via-pipes -q -o small/x.h5 2>err
        check $? small err "seat-pipeline --via-pipes (${kb}k)"; rm -f small/*
        seat-pipeline ingest -i ell.csv -o small/x.h5 2>err
        check $? small err "seat-pipeline ingest (${kb}k)"; rm -f small/*
        seat-pipeline merge -o small/x.h5 big.h5 2>err
        check $? small err "seat-pipeline merge (${kb}k)"; rm -f small/*
        umount small
    done
    [ $full -ge 3 ] || fail "the disk filled only $full times: sizes too large"
    # a disk just too small for the finished archive: it fills at the end,
    # when the close writes the last metadata
    seat-convert -i big.csv -o fits.h5 || fail "fits.h5"
    seat-pipeline --posture normal,erected --recline 90:180:4 -q -o fits2.h5 ||
        fail "fits2.h5"
    for f in fits.h5 fits2.h5; do
        kb=$(( $(wc -c < $f) / 1024 - 8 ))
        mount -t tmpfs -o size=${kb}k tmpfs small || fail "mount ${kb}k"
        if [ $f = fits.h5 ]; then
            seat-convert -i big.csv -o small/x.h5 2>err
        else
            seat-pipeline --posture normal,erected --recline 90:180:4 -q -o small/x.h5 2>err
        fi
        st=$?
        [ $st = 74 ] || { cat err; fail "$f in ${kb}k: exit $st, want 74"; }
        check $st small err "$f in ${kb}k"
        grep -q 'No space left on device' err || fail "$f: no cause in: $(cat err)"
        umount small
    done
else
    echo "no tmpfs (not root?): only the ulimit -f part"
fi

# ulimit -f (blocks of 512 bytes) with SIGXFSZ ignored: write() fails EFBIG
mkdir lim
for blocks in 20 100 300; do
    (trap '' XFSZ; ulimit -f $blocks; seat-convert -i big.csv -o lim/x.h5) 2>err
    check $? lim err "seat-convert, ulimit -f $blocks"; rm -f lim/*
    (trap '' XFSZ; ulimit -f $blocks; seat-segment --recline 90:180:1 -o lim/x.h5) 2>err
    check $? lim err "seat-segment -o, ulimit -f $blocks"; rm -f lim/*
    (trap '' XFSZ; ulimit -f $blocks;
     seat-pipeline --posture normal,erected --recline 90:180:2 -q -o lim/x.h5) 2>err
    check $? lim err "seat-pipeline sweep, ulimit -f $blocks"; rm -f lim/*
done
(trap '' XFSZ; ulimit -f 20; seat-convert -i big.csv -o lim/x.h5) 2>err
grep -q 'x.h5' err || fail "the message does not name the file: $(cat err)"
exit 0
