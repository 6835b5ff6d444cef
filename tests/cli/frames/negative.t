# A negative reading is refused, naming the file, the frame's line and the
# cell: here a layout whose third sensor points at field 3, which holds
# the -99 a disconnected IMU writes in the Sensomative logs.  Summed, it
# would give a peak of -99 for a frame of 0, 0, -99.  --allow-negative
# keeps it (sum 5 + 7 - 99 = -87 on line 2, the peak 7).  seat-compare
# shares the reader options (formats/sensor_option.c).
printf 'sensor,column,u_m,v_m,w_m,h_m\na,1,-0.05,0.1,0.04,0.04\nb,2,0,0.1,0.04,0.04\nc,3,0.05,0.1,0.04,0.04\n' > lay.csv
printf '0,0,1\n5,7,-99\n1,1,1\n' > log.csv
fail=0
seat-frames --layout lay.csv log.csv > out 2> err; st=$?
[ $st -eq 65 ] || { echo "exit $st, not 65"; fail=1; }
grep -q '^seat-frames: log.csv:2: frame 2, pad 1, row 1, column 3: reading -99 is negative' err ||
    { echo "message:"; cat err; fail=1; }
[ -s out ] && { echo "output written"; fail=1; }
seat-frames --layout lay.csv --allow-negative log.csv > out 2> err || { echo "--allow-negative: exit $?"; cat err; fail=1; }
awk -F, '/^#frame/{for(i=2;i<=NF;i++)c[$i]=i}
         /^frame,2,/{n++; if ($c["sum"] != -87 || $c["peak"] != 7) {print "frame 2:", $0; exit 1}}
         END{exit n != 1}' out || { echo "frame 2 with --allow-negative"; fail=1; }
seat-compare --sensor log.csv --layout lay.csv < /dev/null > out 2> err; st=$?
[ $st -eq 65 ] && grep -q 'log.csv:2: .*reading -99 is negative' err ||
    { echo "seat-compare: exit $st"; cat err; fail=1; }
exit $fail
