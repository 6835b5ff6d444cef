# ? shows the help generated from the key table, listing every key the
# issue names; ? again goes back to the maps.
. "$CASE_DIR/tmux.inc"

start TERM=tmux-256color seat-tui
wait_for 'load on the backrest'
# the key line under the maps
screen | grep -q 'q quit' || fail "no key line"
keys '?'
wait_for 'seat-tui  help'
for k in 'Left +recline -1 deg' 'Right +recline \+1 deg' 'PgUp +recline -10 deg' \
         'PgDn +recline \+10 deg' 'p +next posture' 't +tilt -0.05' 'T +tilt \+0.05' \
         'f +friction -0.05' 'F +friction \+0.05' '\[ +previous sensor frame' \
         '\] +next sensor frame' 'b +next named body' 's +save' 'q +quit' \
         'Up +sensor frame -10 \(k\)' 'Down +sensor frame \+10 \(j\)' \
         '\{ +sensor frame -100' '\} +sensor frame \+100' 'g +go to frame N' \
         'Space +play / pause' 'n +next pad' 'c +lock / unlock colour scale' \
         'z +zoom into the ROI'; do
    screen | grep -Eq "$k" || fail "help does not list: $k"
done
keys '?'
wait_for 'load on the backrest'
keys q
ended

# at 80x24 the keys go in two columns: the last one (^L) is still listed
T kill-server >/dev/null 2>&1
start TERM=tmux-256color seat-tui
T resize-window -t t -x 80 -y 24 2>/dev/null || T refresh-client -C 80,24
wait_for 'load on the backrest'
keys '?'
wait_for 'seat-tui  help'
screen | grep -Eq '\^L +redraw' || fail "80x24 help does not reach ^L"
screen | grep -Eq 'Left +recline -1 deg' || fail "80x24 help lost Left"
screen | awk 'length > 80 {bad = 1} END {exit bad}' || fail "80x24 help wider than 80"
keys q q
ended
exit 0
