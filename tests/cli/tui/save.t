# s asks for a file name: a stream for NAME.csv, an archive for NAME.h5;
# Esc cancels.
. "$CASE_DIR/tmux.inc"

start TERM=tmux-256color seat-tui --roi 0.08:0.2 --recline 140
wait_for 'load on the backrest'
keys s
wait_for 'save to'
keys -l 'case.csv'
keys Enter
wait_for 'saved case\.csv'
[ -s case.csv ] || fail "case.csv not written"
grep -q '^#case,' case.csv || fail "no case header"
grep -Eq '^case,tui,normal,140,' case.csv || fail "no case record for 140 deg"
# README.md: nine segments and nine forces per case
[ "$(grep -c '^segment,' case.csv)" = 9 ] || fail "not nine segment records"
[ "$(grep -c '^force,' case.csv)" = 9 ] || fail "not nine force records"
grep -q '^ellipse,' case.csv || fail "no ellipse records"

keys s
wait_for 'save to'
keys -l 'case.h5'
keys Enter
wait_for 'saved case\.h5|not saved'
screen | grep -q 'saved case\.h5' || fail "archive not saved"
# an archive starts with the HDF5 signature
[ "$(od -An -c -N4 case.h5 | tr -d ' ')" = '211HDF' ] || fail "case.h5 is not HDF5"
# the same case both ways: the archive converted back is the stream
# (README.md: a stream converted to HDF5 and back is identical)
seat-convert -i case.h5 > back.csv || fail "seat-convert cannot read case.h5"
cmp -s back.csv case.csv || { diff case.csv back.csv | head; fail "archive and stream differ"; }

keys s
wait_for 'save to'
keys -l 'x.csv'
keys Escape
wait_for 'not saved'
[ -e x.csv ] && fail "Esc still saved"
keys q
ended

# with a sensor frame shown, a metric record names the frame
sensor="$SEAT_DATASETS/recordings/sensomative_wheelchair/data/csv_files/user1_s1.csv"
if [ -r "$sensor" ]; then
    start TERM=tmux-256color seat-tui --roi 0.08:0.2 --sensor "$sensor" --frame 7
    wait_for 'sensor frame 7 '
    keys s
    wait_for 'save to'
    keys -l 'm.csv'
    keys Enter
    wait_for 'saved m\.csv'
    grep -q '^#metric,case,frame,roi,r,gain,' m.csv || fail "no metric header"
    grep -q '^metric,tui,7,0.08:0.2,' m.csv || fail "no metric record for frame 7"
    keys q
    ended
fi
exit 0
