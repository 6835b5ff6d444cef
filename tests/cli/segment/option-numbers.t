# Issue 18 item 11: an option's number that overflows or underflows a
# double is a range error with its own message (exit 64), not "not a
# number"; hexadecimal, inf and nan are not numbers; the ends of a checked
# range are accepted (they are documented in --help).
fail=0
say() { echo "$*"; fail=1; }
refused() { # WANT-MESSAGE PROGRAM ARGS...
    msg=$1; shift
    "$@" </dev/null >out 2>err; st=$?
    [ $st -eq 64 ] || say "$*: exit $st, want 64"
    grep -qF -- "$msg" err || { say "$*: message"; cat err; }
}
refused "--scale-kPa: '1e-308' is out of range: too close to zero for a double (underflow); the range is [1e-06, 1e+06]" seat-tui --scale-kPa 1e-308 --dump
refused "--scale-kPa: '1e400' is out of range: too large for a double (overflow)" seat-tui --scale-kPa 1e400 --dump
refused "--gravity: '1e-320' is out of range: too close to zero" seat-forces --gravity 1e-320
refused "--du-m: '0x1p-3' is not a number" seat-map --du-m 0x1p-3
refused "--tilt: 'nan' is not a number" seat-tui --tilt nan --dump
refused "--recline: 'inf' is not a number" seat-tui --recline inf --dump
refused "--recline: 180.0001 is outside [90, 180]" seat-tui --recline 180.0001 --dump
refused "--grid-mm: 0.19 is outside [0.2, 100]" seat-pipeline --grid-mm 0.19 -o x.h5
refused "--jobs: '99999999999999999999' is out of range: too large for an integer; the range is [1, 256]" seat-pipeline --jobs 99999999999999999999 -o x.h5
refused "--cols: ' 30' is not an integer" seat-map --cols ' 30'
# the documented ends of --grid-mm (seat-pipeline --help) are accepted
range=$(seat-pipeline --help | sed -n 's/.*--grid-mm MM .*mm, \([0-9.]*\) to \([0-9.]*\) .*/\1 \2/p')
[ "$range" = "0.2 100" ] || say "--help documents --grid-mm as '$range'"
for mm in $range; do
    seat-pipeline --grid-mm "$mm" -o "g$mm.h5" >out 2>err || { say "--grid-mm $mm refused"; cat err; }
done
exit $fail
