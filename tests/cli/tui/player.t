# seat-tui as a recording player, driven through tmux: g N Enter goes to the
# frame numbered N, Down/Up and j/k step ten frames, } and { a hundred,
# stopping at the first frame; Space plays the recording (the Sensomative
# file has no times: the default 10 frames/s, said on the status line) and
# pauses it (the frame then stays); c locks and unlocks the colour scale;
# z zooms into the region of interest (0.08-0.20 m: no height label above
# it); the recline stops at 180 deg with a status line; h/l step it as
# Left/Right do; n says a one-pad file has one pad; q quits.
. "$CASE_DIR/tmux.inc"
W="$SEAT_DATASETS/recordings/sensomative_wheelchair/data/csv_files"
[ -r "$W/user1_s1.csv" ] || { echo "no recording at $W"; exit 1; }

start TERM=tmux-256color NO_COLOR=1 seat-tui --roi 0.08:0.2 --sensor "$W/user1_s1.csv"
wait_for 'sensor frame 1 \(1/3089\)'
keys g 1 2 3 Enter
wait_for 'sensor frame 123 \(123/3089\)'
keys Down
wait_for 'sensor frame 133 '
keys j
wait_for 'sensor frame 143 '
keys Up k
wait_for 'sensor frame 123 '
keys '}'
wait_for 'sensor frame 223 '
keys '{' '{'
wait_for 'sensor frame 23 '
keys '{'
wait_for 'sensor frame 1 \(1/3089\)'
keys '{'
wait_for 'first frame of 3089'
keys g 9 9 9 9 9 Enter
wait_for 'no frame numbered 99999 \(frames 1 to 3089\)'
screen | grep -q 'sensor frame 1 (1/3089)' || fail "a bad frame number moved the frame"
keys g 7 Escape
wait_for 'stayed on frame 1$'

# play, then pause: the frame moved on and then stays
keys Space
wait_for 'playing at 10 frames/s \(default: the file gives no times\)'
sleep 1
keys Space
wait_for 'paused at frame [0-9]+'
n=$(screen | sed -n 's/.*paused at frame \([0-9]*\).*/\1/p')
[ "$n" -gt 1 ] || fail "playing did not move past frame 1 (paused at $n)"
screen | grep -q "sensor frame $n " || fail "the map is not of frame $n"
sleep 0.5
screen | grep -q "sensor frame $n " || fail "the frame moved on while paused"

keys c
wait_for 'colour scale locked at [0-9.]+ kPa'
screen | grep -q 'scale locked' || fail "no lock in the title"
keys c
wait_for 'colour scale: automatic'

keys z
wait_for 'zoom: roi'
screen | sed -n '3,30p' | grep -Eq '^ 0\.(2[1-9]|[3-9])' && fail "zoomed map shows heights above the ROI"
screen | sed -n '3,30p' | grep -Eq '^ 0\.(0[89]|1[0-9])' || fail "zoomed map has no height label in the ROI"
keys z
wait_for '^ 0\.4[0-9]\|'

keys n
wait_for 'one pad only'

keys NPage NPage NPage NPage NPage
wait_for 'recline   180\.0 deg'
keys l
wait_for 'recline at its limit, 180 deg \(the model takes 90 to 180 deg\)'
keys h
wait_for 'recline   179\.0 deg'

keys q
ended
[ "$(cat status)" = 0 ] || fail "status $(cat status)"
