# n switches the pads of a two-pad file (XSENSOR insoles) and back.
. "$CASE_DIR/tmux.inc"
X="$SEAT_DATASETS/recordings/pressuRe_exports/inst/extdata/xsensor_data.csv"
[ -r "$X" ] || { echo "no recording at $X"; exit 1; }
start TERM=tmux-256color NO_COLOR=1 seat-tui --sensor "$X"
wait_for 'pad 1/2'
keys n
wait_for 'pad 2 of 2'
screen | grep -q 'pad 2/2' || fail "the map title does not say pad 2/2"
keys n
wait_for 'pad 1 of 2'
keys q
ended
