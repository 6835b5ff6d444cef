# lib.inc - helpers for the robust group's .t cases (sourced, not a case).
# expect RC PATTERN OUTFILE CMD...: run CMD (stdout to out.txt, stderr to
# err.txt) under a 1 GB address-space limit so a reader that grows without
# bound fails instead of eating the machine; then assert the exit status is
# RC, stderr matches the grep -E PATTERN, and OUTFILE ("-" for none) does
# not exist.  A failed assertion prints why and counts in $fails.
fails=0
expect() {
    want=$1 pat=$2 outf=$3
    shift 3
    [ "$outf" = - ] || rm -f "$outf"
    ( ulimit -v 1000000; exec "$@" ) >out.txt 2>err.txt </dev/null
    st=$?
    if [ "$st" != "$want" ]; then
        echo "FAIL: $*: status $st, want $want"; sed 's/^/    /' err.txt
        fails=$((fails + 1))
    elif ! grep -Eq -- "$pat" err.txt; then
        echo "FAIL: $*: stderr does not match '$pat':"; sed 's/^/    /' err.txt
        fails=$((fails + 1))
    elif [ "$outf" != - ] && [ -e "$outf" ]; then
        echo "FAIL: $*: $outf exists after the failure"
        fails=$((fails + 1))
    fi
}
# same_file A B: assert the two files are byte-identical.
same_file() {
    if ! cmp -s "$1" "$2"; then
        echo "FAIL: $1 and $2 differ:"; diff "$1" "$2" | head -n 10
        fails=$((fails + 1))
    fi
}
finish() {
    [ "$fails" -eq 0 ] || { echo "$fails failed"; exit 1; }
    exit 0
}
