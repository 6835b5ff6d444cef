#!/bin/sh
# help-filter.sh PROGRAM ARGS... - run PROGRAM; for --help, shape its text
# the way help2man reads a synopsis: "Usage:" first, further forms as "  or:" lines of
# their own (continuations joined), a blank line after them.  Used by `make man` only.
prog=$1; shift
case "$1" in
--help)
    "$prog" --help | awk -v name="$(basename "$prog")" '
        NR == 1 { sub(/^usage:/, "Usage:"); line = $0; inuse = 1; next }
        inuse && $1 == name { print line; line = $0; sub(/^ +/, "  or: ", line); next }
        inuse && /^ +[[-]/ { sub(/^ +/, " "); line = line $0; next }
        inuse { print line; inuse = 0; if ($0 != "") print "" }
        { print }
        END { if (inuse) print line }' ;;
*) exec "$prog" "$@" ;;
esac
