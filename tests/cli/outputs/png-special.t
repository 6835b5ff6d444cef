# Every PNG goes through formats/gnuplot.c and fmt_atomic.  Only nodes made
# here are used, never /dev/null itself.
#
# seat-map --png and seat-material --png onto a character device and a FIFO
# leave them what they were (issue 11); onto a link to a regular file, the
# file gets the PNG and the link stays a link.
fail() { echo "FAIL: $*"; exit 1; }
kind() { stat -c '%F %t,%T' "$1"; }
seat-segment --recline 120,150 | seat-forces | seat-contact > s.csv || fail "stages"
if mknod null c 1 3 2>/dev/null; then
    chmod 666 null
    seat-map --png null -i s.csv || fail "seat-map --png chardev: status $?"
    [ "$(kind null)" = "character special file 1,3" ] || fail "seat-map: null became $(kind null)"
fi
mkfifo fifo
cat fifo > got.png & reader=$!
seat-map --png fifo -i s.csv || fail "seat-map --png fifo: status $?"
wait $reader
head -c 4 got.png | od -An -c | grep -q 'P   N   G' || fail "the FIFO's reader got no PNG"
[ "$(kind fifo)" = "fifo 0,0" ] || fail "fifo became $(kind fifo)"
mkdir real; echo old > real/fig.png; ln -s real/fig.png link.png
seat-map --png link.png -i s.csv || fail "seat-map --png link"
[ -L link.png ] || fail "the link was replaced"
head -c 4 real/fig.png | od -An -c | grep -q 'P   N   G' || fail "real/fig.png is not the PNG"
! ls -a . real | grep -q '\.tmp' || fail "a temporary left"
exit 0
