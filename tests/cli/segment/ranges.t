# Issue 18 item 10: START:STOP:STEP ranges.  The i-th value is the decimal
# START + i*STEP (not a running sum), the last is STOP exactly when STOP is
# on the grid; a range runs upward with STEP > 0, at most 10000000 values;
# a refused value is printed as given.  The expected values are the
# decimals themselves (0.05 * i), compared as text.
fail=0
say() { echo "$*"; fail=1; }
col() { # OPTION-VALUE COLUMN: that column of every case record
    seat-segment $1 | awk -F, -v c="$2" '/^case,/{print $c}'
}
got=$(col "--tilt 0:1:0.05" 7) || say "--tilt 0:1:0.05 failed"
want=$(awk 'BEGIN{for(i=0;i<=20;i++) printf "%s\n", i*5/100}')
[ "$got" = "$want" ] || { say "--tilt 0:1:0.05 values:"; echo "$got" | tr '\n' ' '; echo; }
[ "$(echo "$got" | sed -n 7p)" = 0.3 ] || say "7th tilt is not 0.3"
[ "$(echo "$got" | tail -n 1)" = 1 ] || say "last tilt is not 1"
[ "$(echo "$got" | wc -l)" -eq 21 ] || say "not 21 tilts"
got=$(col "--friction 0:2:0.1" 8) || say "--friction 0:2:0.1 failed"
want=$(awk 'BEGIN{for(i=0;i<=20;i++) printf "%s\n", i/10}')
[ "$got" = "$want" ] || { say "--friction 0:2:0.1 values:"; echo "$got" | tr '\n' ' '; echo; }
# the recline range (expanded case by case, not into a list)
got=$(col "--recline 90:91:0.05" 4)
want=$(awk 'BEGIN{for(i=0;i<=20;i++) printf "%s\n", (9000+5*i)/100}')
[ "$got" = "$want" ] || { say "--recline 90:91:0.05 values:"; echo "$got" | tr '\n' ' '; echo; }
# a STOP off the grid: the last value is the last step below it
got=$(col "--recline 90:100.5:5" 4 | tr '\n' ' ')
[ "$got" = "90 95 100 " ] || say "--recline 90:100.5:5 gave $got"
refused() { # WANT-MESSAGE ARGS...: exit 64 and that message
    msg=$1; shift
    seat-segment "$@" >out 2>err; st=$?
    [ $st -eq 64 ] || say "$*: exit $st, want 64"
    grep -qF -- "$msg" err || { say "$*: message"; cat err; }
    [ -s out ] && say "$*: wrote output"
}
refused "'90:180:1e-300' gives more than 10000000 values" --recline 90:180:1e-300
refused "180.0001 is outside [90, 180]" --recline 180.0001
refused "180.0001 is outside [90, 180]" --recline 100,180.0001
refused "1.0000000000000002 is outside [0, 1]" --tilt 1.0000000000000002
refused "'180:90:5': STOP is below START" --recline 180:90:5
refused "'1:0:0.1': STOP is below START" --tilt 1:0:0.1
refused "'90:180:0': STEP must be above 0" --recline 90:180:0
refused "'0:1:-0.1': STEP must be above 0" --tilt 0:1:-0.1
refused "more than 64 values" --tilt 0:1:0.01
refused "'0x10' is not a number" --friction 0x10
refused "'1e-320' is out of range: too close to zero" --friction 1e-320
refused "'1e999' is out of range: too large" --recline 1e999
refused "'1e999' is out of range: too large" --recline 90:1e999:1
# the same parser behind seat-pipeline
seat-pipeline --tilt 0:1:0.05 --no-maps -o x.h5 >out 2>err || { say "seat-pipeline --tilt 0:1:0.05"; cat err; }
seat-pipeline --recline 90:180:1e-300 -o y.h5 >out 2>err; st=$?
[ $st -eq 64 ] && grep -q 'gives more than' err || { say "seat-pipeline 1e-300: exit $st"; cat err; }
exit $fail
