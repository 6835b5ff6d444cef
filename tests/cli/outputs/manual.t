# The manual cannot drift from the programs: every program's page is made
# from its --help (docs/man/make-page.sh, as `make man` does) and reads with
# man -l (NAME and SYNOPSIS naming the program); seatsim(7) reads too and
# lists each stage's kinds with exactly the columns the stages write; the
# README's generated section is what `make readme` would write now.
fail() { echo "FAIL: $*"; exit 1; }
command -v help2man >/dev/null || fail "help2man is missing (DEB_PKGS has it)"
bindir=$(dirname "$(command -v seat-segment)")
mkdir man
for p in "$bindir"/seat-*; do
    n=$(basename "$p")
    sh "$TOP/docs/man/make-page.sh" "$p" "man/$n.1" || fail "$n: make-page"
    MANWIDTH=80 man -l "man/$n.1" > page 2> err || fail "$n: man -l status $?"
    [ -s err ] && fail "$n: man -l warns: $(cat err)"
    grep -q '^NAME' page || fail "$n: no NAME section"
    sed -n '/^NAME/{n;p;}' page | grep -q "^ *$n  *-  *[A-Za-z]" || fail "$n: NAME line $(sed -n '/^NAME/{n;p;}' page)"
    sed -n '/^SYNOPSIS/{n;p;}' page | grep -q "^ *$n " || fail "$n: SYNOPSIS does not start with $n"
    grep -q '^OPTIONS\|--help' page || fail "$n: no options"
    grep -q 'seatsim(7)' page || fail "$n: no SEE ALSO seatsim(7)"
done
MANWIDTH=80 man -l "$TOP/docs/man/seatsim.7" > page 2> err || fail "seatsim.7: status $?"
[ -s err ] && fail "seatsim.7 warns: $(cat err)"
grep -q '^NAME' page || fail "seatsim.7: no NAME"

# seatsim(7)'s column lists against the headers the stages write.
seat-segment | seat-forces | seat-contact | grep '^#[a-z]' > headers
for kind in case segment force ellipse; do
    want=$(grep "^#$kind," headers | cut -d, -f2- | tr ',' ' ')
    got=$(awk -v k="$kind" 'prev == ".TP" && $0 == ".B " k { getline; on = 1; s = $0; next } { prev = $0 }
        on && /^\./ { print s; exit } on { s = s " " $0 }' "$TOP/docs/man/seatsim.7" |
        tr -d ',' | tr -s ' ')
    [ "$got" = "$want" ] || fail "seatsim.7 $kind: '$got', the stages write '$want'"
done

# The README's generated --help section.
cp "$TOP/README.md" readme.md
sh "$TOP/docs/man/readme-help.sh" "$bindir" readme.md || fail "readme-help"
cmp -s readme.md "$TOP/README.md" ||
    fail "README.md's --help section is stale (make readme): $(diff "$TOP/README.md" readme.md | head -n 5)"
exit 0
