# The issue's "done when": on the paper's subject, step the recline from
# 120 to 150 deg, switch posture, step a sensor frame, resize, quit - and
# check what the screen shows at each step and that the terminal is restored.
. "$CASE_DIR/tmux.inc"
sensor="$SEAT_DATASETS/recordings/pressuRe_exports/inst/extdata/iscan_test.csv"
[ -r "$sensor" ] || { echo "no sensor sample at $sensor"; exit 1; }

start TERM=tmux-256color NO_COLOR=1 seat-tui --recline 120 --sensor "$sensor"
wait_for 'recline   120\.0 deg'
screen | grep -q 'body      paper' || fail "not the paper's subject"
screen | grep -q 'posture   normal' || fail "not the normal posture"
# the simulated map: the left block of the screen, above the scale
map() { screen | sed -n '3,32p' | cut -c1-44; }
map > map120

# Right, Left: one degree each way
keys Right
wait_for 'recline   121\.0 deg'
keys Left
wait_for 'recline   120\.0 deg'
# PgDn three times: 120 -> 150
keys NPage NPage NPage
wait_for 'recline   150\.0 deg'
map > map150
# the normal forces depend on the recline (eq 13), so the map must change
cmp -s map120 map150 && fail "the map did not change from 120 to 150 deg"

keys p
wait_for 'posture   (erected|slouched)'
map > map150e
cmp -s map150 map150e && fail "the map did not change with the posture"

wait_for 'sensor frame [0-9]+ \(1/[0-9]+\)'
keys ']'
wait_for 'sensor frame [0-9]+ \(2/[0-9]+\)'
keys '['
wait_for 'sensor frame [0-9]+ \(1/[0-9]+\)'

# below 80x24 the screen says what it needs; back to size, the maps return
T resize-window -t t -x 70 -y 20
wait_for 'needs at least 80x24; this is 70x20'
T resize-window -t t -x 100 -y 30
wait_for 'recline   150\.0 deg'
wait_gone 'needs at least'

keys q
ended
[ "$(cat status)" = 0 ] || fail "exit status $(cat status), want 0"
# the alternate screen is gone: the shell's line is back, the maps are not
screen | grep -q 'load on the backrest' && fail "the TUI is still on the screen"
exit 0
