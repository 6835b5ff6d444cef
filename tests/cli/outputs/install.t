# make install into a DESTDIR: programs, man pages (man1, man7), datasets
# and docs where PREFIX says; every installed program answers --help, every
# page reads with man -l; a real job run from another folder, with only the
# installed tree on PATH and no SEAT_DATASETS, finds the installed datasets
# (../share/seatsim beside the programs) and writes what the build tree's
# programs write.  The build is the one the suite runs (same B, BIN and
# DATADIR, so nothing is rebuilt).
fail() { echo "FAIL: $*"; exit 1; }
bindir=$(dirname "$(command -v seat-segment)")
if [ "$bindir" = "$TOP/bin" ]; then b=build; else b=$(dirname "$bindir"); fi
datadir=$(cat "$b/datadir.txt" 2>/dev/null || cat "$TOP/$b/datadir.txt") || fail "no datadir.txt in $b"
case "$datadir" in */share/seatsim) prefix=${datadir%/share/seatsim} ;;
*) echo "DATADIR $datadir is not PREFIX/share/seatsim"; exit 77 ;; esac
root=$PWD/root
make -s -C "$TOP" install DESTDIR="$root" PREFIX="$prefix" DATADIR="$datadir" \
    B="$b" BIN="$bindir" > make.log 2>&1 || { cat make.log; fail "make install"; }
r=$root$prefix
programs=$(cd "$bindir" && ls seat-*)
[ $(echo $programs | wc -w) = 12 ] || fail "not twelve programs: $programs"
for p in $programs; do
    [ -x "$r/bin/$p" ] || fail "$p not installed"
    [ -f "$r/share/man/man1/$p.1" ] || fail "$p.1 not installed"
    MANWIDTH=80 man -l "$r/share/man/man1/$p.1" | grep -q '^NAME' || fail "man -l $p.1"
    "$r/bin/$p" --help > out || fail "installed $p --help: status $?"
    head -n 1 out | grep -q "^usage: $p" || fail "installed $p --help"
done
MANWIDTH=80 man -l "$r/share/man/man7/seatsim.7" | grep -q '^NAME' || fail "man -l seatsim.7"
for f in bodies.csv seats; do [ -e "$r/share/seatsim/$f" ] || fail "dataset $f not installed"; done
[ -f "$r/share/doc/seatsim/README.md" ] || fail "README not installed"
[ -f "$r/share/doc/seatsim/model.md" ] || fail "docs not installed"

# The job from elsewhere, with only the installed programs.
want=$PWD/want.csv
seat-segment --recline 120,150 | seat-forces | seat-contact | grep -v '^##' > "$want" ||
    fail "build-tree job"
mkdir elsewhere
(
    cd elsewhere || exit 1
    unset SEAT_DATASETS
    PATH=$r/bin:/usr/bin:/bin
    seat-segment --recline 120,150 | seat-forces | seat-contact > got.csv || exit 1
    seat-pipeline --recline 120,150 -o run.h5 -q || exit 2
    seat-convert -i run.h5 --kind ellipse > ellipse.csv || exit 3
) || fail "installed job: step $?"
grep -v '^##' elsewhere/got.csv | cmp -s - "$want" || fail "installed job: other records"
[ "$(tail -n +2 elsewhere/ellipse.csv | wc -l)" = "$(grep -c '^ellipse,' "$want")" ] ||
    fail "installed seat-pipeline: not the same number of ellipses"

# The compiled-in DATADIR is the last resort: a copy of one program alone
# (no share/ beside it, no SEAT_DATASETS) looks there.
mkdir -p lone/bin
cp "$r/bin/seat-segment" lone/bin/
if [ ! -e "$datadir/bodies.csv" ]; then
    (unset SEAT_DATASETS; lone/bin/seat-segment > /dev/null 2> err); st=$?
    [ $st = 66 ] || fail "lone seat-segment: status $st, want 66"
    grep -q "$datadir/" err || fail "lone seat-segment does not look in $datadir: $(cat err)"
fi
exit 0
