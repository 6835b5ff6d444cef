# A recorded frame beside the map: the Sensomative backrest log with the
# shipped layout.  Its README: 3090 lines, the first one incomplete and
# skipped, so 3089 frames, numbered by position; the 12 sensors sit at
# 0.08-0.335 m (datasets/sensors/sensomative-backrest.csv).
f="$SEAT_DATASETS/recordings/sensomative_wheelchair/data/csv_files/user1_s1.csv"
[ -r "$f" ] || { echo "no sample at $f"; exit 1; }
seat-tui --dump --size 120x40 --roi 0.08:0.2 --sensor "$f" --frame 5 > s 2> err || { cat err; exit 1; }
[ -s err ] && { cat err; exit 1; }
grep -q 'sensor frame 5 (5/3089)' s || { echo "not frame 5 of 3089"; cat s; exit 1; }
grep -q 'agreement, roi 0.08-0.20 m' s || { echo "no agreement panel"; exit 1; }
grep -Eq ' r +(-?[0-9.]+|-)  nrmse' s || { echo "no correlation"; exit 1; }
# the sensor box (columns 46-84) holds readings only where sensors are:
# nothing above the highest sensor's footprint (0.335 + 0.02 m)
awk 'substr($0, 45, 5) ~ /^ 0\.[0-9][0-9]$/ { v = substr($0, 46, 4) + 0 }
     NR > 3 && NR < 16 && v > 0.38 && substr($0, 51, 37) ~ /[^ ]/ {
        print "a reading at v = " v " m, above every sensor"; bad = 1 }
     END { exit bad }' s || exit 1
# the agreement is seat-compare's: the same case and frame through the
# stage programs give the same correlation and gain (3 digits on screen)
seat-tui --dump --size 120x40 --roi 0.08:0.2 --sensor "$f" --frame 500 > s500 || exit 1
grep -q 'sensor frame 500 (500/3089)' s500 || { echo "not frame 500"; exit 1; }
seat-segment --recline 135 | seat-forces | seat-contact |
    seat-compare --sensor "$f" --layout "$SEAT_DATASETS/sensors/sensomative-backrest.csv" \
        --frames 500 --roi 0.08:0.2 | grep '^#\{0,1\}metric' > m.csv || { echo "seat-compare failed"; exit 1; }
want=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i }
                NR == 2 { printf "r %6.3f  gain %.3g raw/kPa\n", $c["r"], 1000 * $c["gain_raw_per_Pa"] }' m.csv)
got_r=$(sed -n 's/.* r \( *-\{0,1\}[0-9.]*\)  nrmse.*/\1/p' s500 | tr -d ' ')
got_g=$(sed -n 's/.* gain \([0-9.e+-]*\) raw\/kPa.*/\1/p' s500)
[ "r $(printf '%6.3f' "$got_r")  gain $got_g raw/kPa" = "$want" ] ||
    { echo "seat-tui: r $got_r gain $got_g; seat-compare: $want"; exit 1; }

# a frame number the file does not have is reported on the screen
# (printed on the screen all the same, and the exit status says so: 64,
# a frame the options asked for that the file does not have)
seat-tui --dump --roi 0.08:0.2 --sensor "$f" --frame 999999 > s2 2> err2; st=$?
[ $st -eq 64 ] || { echo "bad frame: exit $st, want 64"; exit 1; }
grep -q 'no frame numbered 999999' s2 || { echo "bad frame not on screen"; cat s2; exit 1; }
grep -q 'no frame numbered 999999' err2 || { echo "bad frame not on stderr"; exit 1; }
exit 0
