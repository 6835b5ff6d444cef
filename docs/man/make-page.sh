#!/bin/sh
# make-page.sh PROGRAM OUT.1 - the man page of PROGRAM (a built seat-NAME)
# from its --help and --version, with docs/man/seat-NAME.h2m for the NAME
# line, the longer description, examples, environment and see-also.  One
# source: the text --help prints.  Used by `make man` and the tests.
set -e
prog=$1 out=$2
here=$(cd "$(dirname "$0")" && pwd)
name=$(basename "$prog")
abs=$(cd "$(dirname "$prog")" && pwd)/$name
wrap=$(dirname "$out")/.bin/$name
mkdir -p "$(dirname "$wrap")"
# help2man runs the program by name; the wrapper shapes --help for it.
{ echo '#!/bin/sh'; printf 'exec sh "%s" "%s" "$@"\n' "$here/help-filter.sh" "$abs"; } > "$wrap"
chmod +x "$wrap"
help2man -N -s 1 -S seatsim -m "seatsim manual" -i "$here/$name.h2m" \
    -o "$out.tmp" "$wrap"
mv "$out.tmp" "$out"
