# On the Sensomative backrest recordings, the left share seat-compare
# reports (left_meas) follows the participants' leaning.  Ground truth: the
# joystick's turn axis, field 30 (> 0 turn left), which the participants
# drove by leaning.  Checked: the correlation of left_meas with it is above
# 0.7 for both recordings, and the rect_cc circuit (left turns) has a
# larger mean left share than rect_cl (right turns).  Caveat: the layout's
# orientation was chosen on these two files (see the `##` lines of
# datasets/sensors/sensomative-backrest.csv), so this is a regression
# check, not an independent test of the layout.
W="$SEAT_DATASETS/recordings/sensomative_wheelchair/data/csv_files"
[ -r "$W/user1_s1.csv" ] || { echo "no $W"; exit 1; }
for u in user1_s1 user3_s1; do
    seat-compare --sensor "$W/$u.csv" --layout "$TOP/datasets/sensors/sensomative-backrest.csv" \
        --label-field 32 --roi 0:0.5 -i "$CASE_DIR/lumbar.csv" --frames 1:100000 |
        awk -F, '/^#metric/{for(i=2;i<=NF;i++)c[$i]=i} /^metric,even/{print $c["left_meas"] "," $c["label"]}' > left.csv
    tail -n +2 "$W/$u.csv" | tr -d '\r' | cut -d, -f30 > joy.csv
    paste -d, left.csv joy.csv | awk -F, -v u=$u '
        $1 != "" {n++; x=$1; y=$3; sx+=x; sy+=y; sxx+=x*x; syy+=y*y; sxy+=x*y
                  s[$2]+=x; k[$2]++}
        END{r=(n*sxy-sx*sy)/sqrt((n*sxx-sx*sx)*(n*syy-sy*sy))
            printf "%s: %d frames, r(left_meas, joystick turn) = %.3f\n", u, n, r
            if (k["rect_cc"] && k["rect_cl"]) printf "%s: left share rect_cc %.3f, rect_cl %.3f\n", u, s["rect_cc"]/k["rect_cc"], s["rect_cl"]/k["rect_cl"]
            if (r < 0.7) exit 1
            if (k["rect_cc"] && s["rect_cc"]/k["rect_cc"] <= s["rect_cl"]/k["rect_cl"]) exit 1}' || exit 1
done
