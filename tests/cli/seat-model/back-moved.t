# Contacts are found from geometry, not declared: at upright (90 deg) the
# sitter sits free over the ischial tuberosities (docs/model-seat.md eq
# S13b), so a backrest 5 cm further back (a seat file whose H-point is
# 5 cm further from the hinge line and whose pan is 5 cm deeper) is not
# touched in any posture: no back ellipse, back_N 0, the pan and floor
# carry the whole weight.  Reclined to 95 deg the trunk reclines with the
# backrest and leans on it: back ellipses in every posture.
set -e
sed -e 's/^hpoint_x_m,.*/hpoint_x_m,0.14/' -e 's/^pan_depth_m,.*/pan_depth_m,0.50/' \
    "$SEAT_DATASETS/seats/economy.csv" > back5.csv
grep -q '^hpoint_x_m,0.14$' back5.csv
seat-segment --model seat -p normal,erected,slouched --recline 95 | seat-forces | seat-contact > near.csv
seat-segment --model seat -p normal,erected,slouched --recline 90 --seat back5.csv | seat-forces | seat-contact > far.csv
test "$(grep -c '^ellipse,.*,back,winkler,' near.csv)" -ge 3
if grep -q ',back,winkler,' far.csv; then echo "back contact with the backrest 5 cm back"; exit 1; fi
awk -F, '$1 == "#balance" { for (i = 1; i <= NF; i++) b[$i] = i }
  $1 == "balance" { n++; if ($b["back_N"] != 0) bad = 1
      if ($b["pan_N"] + $b["floor_N"] < $b["weight_N"] * (1 - 1e-6)) bad = 1 }
  END { exit bad || n != 3 }' far.csv
