# -o onto what is not a regular file (issue 11): a FIFO, a character device,
# /dev/stdout, a link to a FIFO are written into and stay what they were; a
# link to a regular file is followed (the file replaced in its own folder,
# the link still a link); an archive onto a FIFO is refused (exit 73).
fail() { echo "FAIL: $*"; exit 1; }
kind() { stat -c '%F %t,%T' "$1"; }
no_tmp() { ! ls -a "$@" | grep -q '\.tmp\.' || fail "a temporary left in $*"; }

seat-segment --recline 100:120:10 > want.csv || fail "seat-segment"
grep -v '^##' want.csv > want.body
body() { grep -v '^##' "$1"; }

# A FIFO: the reader gets the whole stream, the FIFO stays a FIFO.
mkfifo fifo
cat fifo > got.csv & reader=$!
seat-segment --recline 100:120:10 -o fifo || fail "stage -o fifo: status $?"
wait $reader
body got.csv | cmp -s - want.body || fail "stage -o fifo: different records"
[ "$(kind fifo)" = "fifo 0,0" ] || fail "fifo became $(kind fifo)"

# A link to the FIFO: written through, both stay.
ln -s fifo to-fifo
cat fifo > got2.csv & reader=$!
seat-segment --recline 100:120:10 -o to-fifo || fail "stage -o link to fifo"
wait $reader
body got2.csv | cmp -s - want.body || fail "link to fifo: different records"
[ -L to-fifo ] && [ "$(kind fifo)" = "fifo 0,0" ] || fail "link to fifo replaced"

# A character device like /dev/null, made here when allowed (root).
if mknod null c 1 3 2>/dev/null; then
    chmod 666 null
    seat-segment -o null || fail "stage -o chardev: status $?"
    [ "$(kind null)" = "character special file 1,3" ] || fail "null became $(kind null)"
    seat-frames --pitch 0.01 -o null "$CASE_DIR/m.csv" || fail "frames -o chardev"
    [ "$(kind null)" = "character special file 1,3" ] || fail "frames: null became $(kind null)"
fi
# The real /dev/null: read-only check that it is still the device.
before=$(stat -c '%F %t,%T %i' /dev/null)
seat-segment -o /dev/null || fail "stage -o /dev/null: status $?"
seat-convert -i want.csv -o /dev/null || fail "convert -o /dev/null"
seat-compare --sensor "$CASE_DIR/m.csv" --pitch 0.01 -i want.csv -o /dev/null || fail "compare -o /dev/null"
[ "$(stat -c '%F %t,%T %i' /dev/null)" = "$before" ] || fail "/dev/null changed"
no_tmp /dev

# /dev/stdout: through a pipe, and onto a file the shell opened (appending).
seat-segment --recline 100:120:10 -o /dev/stdout | body /dev/stdin | cmp -s - want.body ||
    fail "stage -o /dev/stdout | ...: different records"
echo first > log
seat-segment --recline 100:120:10 -o /dev/stdout >> log || fail "-o /dev/stdout >> log"
[ "$(head -n 1 log)" = first ] || fail "-o /dev/stdout >> log lost the first line"
tail -n +2 log | body /dev/stdin | cmp -s - want.body || fail ">> log: different records"

# A link to a regular file in another folder: the file replaced there, with
# its mode; the link stays a link.
mkdir real
echo old > real/out.csv
chmod 640 real/out.csv
ln -s real/out.csv link.csv
seat-segment --recline 100:120:10 -o link.csv || fail "stage -o link: status $?"
[ -L link.csv ] || fail "the link was replaced"
body real/out.csv | cmp -s - want.body || fail "link: the real file has other records"
[ "$(stat -c %a real/out.csv)" = 640 ] || fail "mode $(stat -c %a real/out.csv), want 640"
ln -s real/out.csv link.h5
seat-convert -i want.csv -o link.h5 || fail "convert -o link.h5"
[ -L link.h5 ] || fail "convert replaced the link"
head -c 4 real/out.csv | od -c | grep -q 'H   D   F' || fail "link.h5: the real file is not the archive"
no_tmp . real

# seat-frames and seat-compare -o onto a FIFO.
cat fifo > got3.csv & reader=$!
seat-frames --pitch 0.01 -o fifo "$CASE_DIR/m.csv" || fail "frames -o fifo"
wait $reader
grep -c '^frame,' got3.csv | grep -qx 2 || fail "frames -o fifo: not 2 frames"

# An archive cannot go into a FIFO: refused before anything is written.
ln -s fifo to-fifo.h5
for t in to-fifo.h5; do
    seat-convert -i want.csv -o $t 2>err; st=$?
    [ $st = 73 ] || fail "convert -o $t: status $st, want 73"
    grep -q "seat-convert: cannot write an archive into $t: it is a FIFO" err ||
        fail "convert -o $t: message $(cat err)"
    seat-segment -o $t 2>err; st=$?
    [ $st = 73 ] || fail "segment -o $t: status $st, want 73"
    grep -q "FIFO" err || fail "segment -o $t: message $(cat err)"
done
[ "$(kind fifo)" = "fifo 0,0" ] || fail "fifo became $(kind fifo)"
no_tmp .
# A directory: cannot create, 73.
mkdir d
seat-segment -o d 2>err; st=$?
[ $st = 73 ] || fail "-o directory: status $st"
exit 0
