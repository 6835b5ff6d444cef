# lib.inc - helpers for the robust group's .t cases (sourced, not a case).
# expect RC PATTERN OUTFILE CMD...: run CMD (stdout to out.txt, stderr to
# err.txt) under a 1 GB address-space limit so a reader that grows without
# bound fails instead of eating the machine; then assert the exit status is
# RC, stderr matches the grep -E PATTERN, and OUTFILE ("-" for none) does
# not exist.  A failed assertion prints why and counts in $fails.
fails=0
# A sanitizer build reserves terabytes of address space: no limit there.
vlimit=1000000
ldd "$(command -v seat-forces)" 2>/dev/null | grep -q 'lib[at]san' &&
    vlimit=unlimited
expect() {
    want=$1 pat=$2 outf=$3
    shift 3
    [ "$outf" = - ] || rm -f "$outf"
    ( ulimit -v $vlimit; exec "$@" ) >out.txt 2>err.txt </dev/null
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
# setcol KIND COL VALUE IN OUT: copy IN to OUT with column COL of the first
# KIND record set to VALUE (records without quoted commas); prints that
# record's line number.
setcol() {
    awk -F, -v OFS=, -v kind="$1" -v col="$2" -v val="$3" '
        $1 == "#" kind { for (i = 2; i <= NF; i++) if ($i == col) c = i }
        $1 == kind && c && !done { $c = val; done = 1; print NR > "/dev/stderr" }
        { print }' "$4" 2>setcol.line > "$5"
    cat setcol.line
}
# dropcol KIND COL IN OUT: copy IN to OUT without column COL of KIND.
dropcol() {
    awk -F, -v OFS=, -v kind="$1" -v col="$2" '
        $1 == "#" kind { for (i = 2; i <= NF; i++) if ($i == col) c = i }
        ($1 == "#" kind || $1 == kind) && c {
            s = ""; for (i = 1; i <= NF; i++) if (i != c) s = s (s == "" ? "" : ",") $i
            print s; next }
        { print }' "$3" > "$4"
}
