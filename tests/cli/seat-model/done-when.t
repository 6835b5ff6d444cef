# The issue's stage chain for the whole seat: every case of
# seat-segment --model seat --recline 90:180:5 | seat-forces | seat-contact
# has Winkler ellipses on the pan, on the backrest too once reclined (at
# 90 deg the sitter sits free of it: docs/model-seat.md S13b, no back
# ellipse and back_N 0), and one balance
# record that meets the issue's bounds (residual_N <= 1e-6 weight,
# residual_Nm <= 1e-6 weight x stature, stature 1.75 m), with the weight
# of the 85 kg body (85 x 9.80665 N); the back's share grows from 90 to
# 180 deg.
set -e
seat-segment --model seat --recline 90:180:5 | seat-forces | seat-contact > out.csv
awk -F, '
  $1 == "#ellipse" { for (i = 1; i <= NF; i++) e[$i] = i }
  $1 == "#balance" { for (i = 1; i <= NF; i++) b[$i] = i }
  $1 == "case" { n_case++ }
  $1 == "ellipse" { s[$2 "," $e["surface"]]++
      if ($e["law"] != "winkler") { print "law " $0; bad = 1 } }
  $1 == "balance" { n_bal++; id[n_bal] = $2; W = $b["weight_N"]
      if (W - 833.56525 > 1e-6 || W - 833.56525 < -1e-6) { print "weight " W; bad = 1 }
      if ($b["residual_N"] > 1e-6 * W || $b["residual_Nm"] > 1e-6 * W * 1.75) {
          print "residual " $0; bad = 1 }
      share[n_bal] = $b["back_N"] / W }
  END {
      if (n_case != 19 || n_bal != 19) { print n_case " cases, " n_bal " balances"; bad = 1 }
      for (k = 1; k <= n_bal; k++)
          if ((k > 1 && !s[id[k] ",back"]) || !s[id[k] ",pan"]) { print id[k] " lacks a surface"; bad = 1 }
      if (s[id[1] ",back"] || share[1] != 0) { print "back contact at 90 deg"; bad = 1 }
      if (!(share[1] < share[10] && share[10] < share[19])) {
          print "back share " share[1] " " share[10] " " share[19]; bad = 1 }
      exit bad }' out.csv
