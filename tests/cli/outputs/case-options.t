# Issue 12: one case-option table behind seat-segment, seat-pipeline and
# seat-tui (stages/segment/seg_caseopt.c).  For every case option the same
# out-of-range or malformed value gives status 64, nothing on stdout and
# the same two stderr lines, the program's name aside; a valid value (the
# ends of each range among them) is accepted by all three.
# Independent expectations: recline 90-180 deg is the paper's domain
# (section 2.1); the tilt a of eq 32 is a share, 0-1; every subject of
# ANSUR II (datasets/ansur2/ansur2.csv, extremes taken here by awk) must be
# a valid body, and a 5 kg adult must not; the messages are the wording
# README.md documents ("--OPT: V is outside [LO, HI]", "'T' is not a
# number", "'N' is unknown (datasets/...)").
fail=0
say() { echo "FAIL: $*"; fail=1; }
progs="seat-segment seat-pipeline seat-tui"

# run PROG ARGS...: the program on one case, its own way to run headless
run() {
    p=$1; shift
    rm -f x.h5
    case $p in
    seat-segment) seat-segment "$@" ;;
    seat-pipeline) seat-pipeline "$@" --no-maps -o x.h5 ;;
    seat-tui) seat-tui "$@" --dump --size 80x24 ;;
    esac </dev/null >out 2>err
}

# refused MESSAGE ARGS...: status 64, stderr the one line
# "PROG: MESSAGE (see --help)", no output, in all three programs
refused() {
    msg=$1; shift
    for p in $progs; do
        run $p "$@"; st=$?
        printf '%s: %s (see --help)\n' "$p" "$msg" > want
        [ $st -eq 64 ] || say "$p $*: status $st, want 64"
        cmp -s want err || { say "$p $*: stderr"; diff want err; }
        [ -s out ] && say "$p $*: wrote to stdout"
        [ -e x.h5 ] && say "$p $*: left x.h5"
    done
}

# accepted ARGS...: status 0 in all three
accepted() {
    for p in $progs; do
        run $p "$@" || { say "$p $*: refused"; cat err; }
    done
}

# option | refused value | the message after "PROG: "
refusals="posture|lounging|--posture: 'lounging' is unknown (datasets/spine-postures.csv)
posture|normal,,erected|--posture: 'normal,,erected' is not a list of at most 64 names
recline|89.99|--recline: 89.99 is outside [90, 180]
recline|180.0001|--recline: 180.0001 is outside [90, 180]
recline|90:185:5|--recline: 185 is outside [90, 180]
recline|90:180:0|--recline: '90:180:0': STEP must be above 0
recline|abc|--recline: 'abc' is not a number
recline|1e999|--recline: '1e999' is out of range: too large for a double (overflow)
body|giant|--body: 'giant' is unknown (datasets/bodies.csv)
stature-m|0.49|--stature-m: 0.49 is outside [0.5, 2.5]
stature-m|2.51|--stature-m: 2.51 is outside [0.5, 2.5]
stature-m|1.7m|--stature-m: '1.7m' is not a number
mass-kg|5|--mass-kg: 5 is outside [10, 300]
mass-kg|-70|--mass-kg: -70 is outside [10, 300]
mass-kg|300.5|--mass-kg: 300.5 is outside [10, 300]
waist-m|0.29|--waist-m: 0.29 is outside [0.3, 2.5]
chest-m|2.6|--chest-m: 2.6 is outside [0.3, 2.5]
chest-m|inf|--chest-m: 'inf' is not a number
tilt|1.5|--tilt: 1.5 is outside [0, 1]
tilt|-0.1|--tilt: -0.1 is outside [0, 1]
tilt|0x1|--tilt: '0x1' is not a number
tilt||--tilt: empty value
friction|2.01|--friction: 2.01 is outside [0, 2]
friction|1e-320|--friction: '1e-320' is out of range: too close to zero for a double (underflow)
seat|bench|--seat: seat 'bench' is unknown (no seats/bench.csv in the datasets folder)
model|both|--model: 'both' is unknown (paper or seat)"
printf '%s\n' "$refusals" > refusals
while IFS='|' read -r opt val msg; do
    refused "$msg" --$opt "$val"
done < refusals

# the short letters are the same options
refused "--posture: 'lounging' is unknown (datasets/spine-postures.csv)" -p lounging
refused "--body: 'giant' is unknown (datasets/bodies.csv)" -b giant
refused "--tilt: 1.5 is outside [0, 1]" -t 1.5

# valid values: the documented ends of every range, and names
for v in "--recline 90" "--recline 180" "--stature-m 0.5" "--stature-m 2.5" \
         "--mass-kg 10" "--mass-kg 300" "--waist-m 0.3" "--chest-m 2.5" \
         "--tilt 0" "--tilt 1" "--friction 0" "--friction 2" \
         "-p erected" "-b male-p95" "-t 0.25" "--body ansur2:female:p25" \
         "--seat economy-headrest" "--model seat"; do
    accepted $v
done

# every ANSUR II subject's stature, mass, waist and chest is a valid body
ext=$(awk -F, '!/^#/ && $1 != "subjectid" {
        for (k = 3; k <= 10; k++) { if (!(k in lo) || $k < lo[k]) lo[k] = $k
                                    if (!(k in hi) || $k > hi[k]) hi[k] = $k } }
      END { printf "%s %s %s %s %s %s %s %s", lo[3]/1000, hi[3]/1000, lo[4]/10,
            hi[4]/10, lo[10]/1000, hi[10]/1000, lo[9]/1000, hi[9]/1000 }' \
      "$SEAT_DATASETS/ansur2/ansur2.csv")
set -- $ext
[ $# -eq 8 ] || say "ANSUR II extremes: '$ext'"
accepted --stature-m $1 --mass-kg $3 --waist-m $5 --chest-m $7
accepted --stature-m $2 --mass-kg $4 --waist-m $6 --chest-m $8

# the value given is the case's value (seat-segment's case record)
seat-segment --stature-m 0.5 --mass-kg 300 --tilt 1 --friction 2 --recline 90 \
    | awk -F, '/^case,/ { print $4, $5, $6, $7, $8 }' > got
echo "90 0.5 300 1 2" > want
cmp -s want got || { say "case record"; cat got; }

# seat-tui shows one case: a list is refused, a one-value range is not
run seat-tui --recline 100,120; st=$?
[ $st -eq 64 ] || say "seat-tui a list: status $st"
grep -qF "seat-tui: --recline: '100,120' gives 2 cases" err || { say "seat-tui a list"; cat err; }
run seat-tui --recline 135:135:5 || say "seat-tui a one-value range refused"

# one set of --help lines: the same text in all three (seat-tui without the
# population's options), each range as the table above refuses it
helpblock() { # PROG: its case-option lines, blanks squeezed
    "$1" --help | awk '
        /^  +(-[a-z], )?--[a-z-]+/ { name = $0; sub(/^ *(-[a-z], )?--/, "", name)
                                    sub(/ .*/, "", name)
                                    on = name ~ /^(posture|recline|body|population|sample|seed|stature-m|mass-kg|waist-m|chest-m|tilt|friction|seat|model)$/ }
        on { gsub(/  +/, " "); print }'
}
helpblock seat-segment > seg.help
helpblock seat-pipeline > pl.help
helpblock seat-tui > tui.help
[ "$(grep -c -- '--' seg.help)" -ge 14 ] || say "seat-segment --help: case options missing"
cmp -s seg.help pl.help || { say "seat-pipeline's case options are not seat-segment's"; diff seg.help pl.help; }
awk '/^ *--(population|sample|seed) /{skip=1; next} /^ *(-[a-z], )?--/{skip=0} !skip' seg.help > seg1.help
cmp -s seg1.help tui.help || { say "seat-tui's case options are not seat-segment's"; diff seg1.help tui.help; }
for r in "recline 90-180" "stature-m 0.5-2.5" "mass-kg 10-300" "waist-m 0.3-2.5" \
         "chest-m 0.3-2.5" "tilt 0-1" "friction 0-2"; do
    set -- $r
    grep -- "--$1 " seg.help | grep -qF -- " $2" || say "--help does not give --$1 as $2"
done
exit $fail
