# Every program answers -h/--help (usage on stdout, status 0, nothing on
# stderr) and -V/--version ("seat-NAME (seatsim) VERSION", VERSION as
# stages/cli/cli.h defines it), and an unknown option with status 64.  The
# table is checked against the programs the build made, so a new program
# cannot slip past it.
fail() { echo "FAIL: $*"; exit 1; }
programs="seat-segment seat-forces seat-contact seat-map seat-frames
seat-compare seat-fit seat-pipeline seat-tui seat-convert seat-material seat-calibrate"
version=$(sed -n 's/^#define SEAT_VERSION "\(.*\)"$/\1/p' "$TOP/stages/cli/cli.h")
[ -n "$version" ] || fail "no SEAT_VERSION in cli.h"
bindir=$(dirname "$(command -v seat-segment)")
built=$(cd "$bindir" && ls seat-* | sort | tr '\n' ' ')
listed=$(printf '%s\n' $programs | sort | tr '\n' ' ')
[ "$built" = "$listed" ] || fail "built programs '$built' are not the table '$listed'"
for p in $programs; do
    for h in -h --help; do
        $p $h > out 2> err; st=$?
        [ $st = 0 ] || fail "$p $h: status $st"
        [ -s err ] && fail "$p $h: stderr: $(cat err)"
        head -n 1 out | grep -q "^usage: $p" || fail "$p $h: first line $(head -n 1 out)"
        grep -q -- '-h, --help' out || fail "$p $h: does not list -h, --help"
        grep -q -- '-V, --version' out || fail "$p $h: does not list -V, --version"
    done
    for v in -V --version; do
        $p $v > out 2> err; st=$?
        [ $st = 0 ] || fail "$p $v: status $st"
        [ -s err ] && fail "$p $v: stderr: $(cat err)"
        [ "$(cat out)" = "$p (seatsim) $version" ] || fail "$p $v: '$(cat out)'"
    done
    $p --bogus > out 2> err; st=$?
    [ $st = 64 ] || fail "$p --bogus: status $st, want 64"
    grep -q -- "--bogus" err || fail "$p --bogus: message does not name the option"
done
exit 0
