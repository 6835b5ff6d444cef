# Every usage error of every program is one line: the program's basename
# (run here through bin/../bin/PROG, so a message that printed argv[0]
# would show the path), a colon, the message and " (see --help)"; status
# 64 and nothing on stdout (stages/cli/cli.h: cli_usage_error, and
# cli_report for an ERR_USAGE found later, such as a --frames range the
# file does not have).  The table is checked against the programs the
# build made, so a new program cannot slip past it.
fail() { echo "FAIL: $*"; exit 1; }
bindir=$(dirname "$(command -v seat-segment)")
P="$bindir/../$(basename "$bindir")"
printf '0,2\n3,4\n' > m.csv
# program | words that are a usage error after the options are read
table='seat-segment|--recline 500
seat-forces|--gravity 0
seat-contact|--surface-degree 9
seat-map|--cols 5
seat-map|-o map.txt
seat-frames|--pad 0
seat-frames|--format matrix m.csv
seat-compare|--rate 0
seat-compare|--sensor m.csv --pitch 0.02 --units kPa --frames 5 -i /dev/null
seat-fit|--fit bogus
seat-pipeline|--jobs 0
seat-pipeline|--recline 120
seat-tui|--size 0x0
seat-tui|--dump --bench 3
seat-convert|-f xml
seat-material|--degree 9
seat-calibrate|surplus'
built=$(cd "$bindir" && ls seat-* | sort -u | tr '\n' ' ')
listed=$(printf '%s\n' "$table" | cut -d'|' -f1 | sort -u | tr '\n' ' ')
[ "$built" = "$listed" ] || fail "built '$built' are not the table '$listed'"
printf '%s\n' "$table" | while IFS='|' read -r p words; do
    # shellcheck disable=SC2086 # the words are split on purpose
    "$P/$p" $words < /dev/null > out 2> err; st=$?
    [ $st = 64 ] || fail "$p $words: status $st, want 64"
    [ -s out ] && fail "$p $words: wrote to stdout"
    [ "$(wc -l < err)" = 1 ] || { cat err; fail "$p $words: $(wc -l < err) lines on stderr, want 1"; }
    case $(cat err) in
    "$p: "*" (see --help)") ;;
    *) fail "$p $words: '$(cat err)' is not '$p: ... (see --help)'" ;;
    esac
done || exit 1
exit 0
