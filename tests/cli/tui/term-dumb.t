# Issue 18 item 11: on a terminal without cursor addressing (TERM=dumb has
# no 'cup' in its terminfo) seat-tui refuses with a message and exit 64,
# the terminal as it was, instead of drawing the screen on one line; the
# same program on a real terminal type starts.
. "$CASE_DIR/tmux.inc"
start TERM=dumb seat-tui
ended
[ "$(cat status)" = 64 ] || fail "TERM=dumb: status $(cat status), want 64"
screen | grep -q "terminal 'dumb' cannot move the cursor" || fail "TERM=dumb: no message"
screen | grep -q 'load on the backrest' && fail "TERM=dumb: drew the screen"
start TERM=tmux-256color seat-tui
wait_for 'load on the backrest'
keys q
ended
[ "$(cat status)" = 0 ] || fail "tmux-256color: status $(cat status)"
# --dump needs no terminal at all
TERM=dumb seat-tui --dump > dump.txt || { echo "TERM=dumb --dump failed"; exit 1; }
grep -q 'load on the backrest' dump.txt || { echo "--dump: no screen"; exit 1; }
exit 0
