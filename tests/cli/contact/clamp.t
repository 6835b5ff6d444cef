# A load beyond the moduli's range: 600 N on the lumbar segment (case c000001 of two at 150 deg) puts eq 30's
# root above P* = 22.2 kPa, where the paper's moduli (eq 28-29) lose it.
#  - default (clamp): the case solves, the ellipse has moduli_clamped = 1
#    and moduli equal to eq 28-29 evaluated at the bound, 22200 Pa (the
#    polynomials as printed, evaluated here by awk), status 0;
#  - --moduli strict: an error record for the case, one stderr line,
#    status 65, and the next case is still solved (its six ellipses: lumbar,
#    thoracic-2, thoracic-1 at 150 deg).
set -e
seat-segment --recline 150,150 | seat-forces |
awk -F, -v OFS=, '$1 == "#force" { for (i = 1; i <= NF; i++) if ($i == "fn_N") c = i }
  $1 == "force" && $2 == "c000001" && $3 == 5 { $c = 600 } { print }' > in2.csv
grep -q '^force,c000001,5,1' in2.csv
seat-contact -i in2.csv > out.csv
awk -F, 'BEGIN { x = 22200
    Es = 2.958e-12*x^4 - 1.549e-7*x^3 + 0.002783*x^2 - 8.344*x + 65490
    Eh = 6.383e-12*x^4 - 2.868e-7*x^3 + 0.004635*x^2 - 8.545*x + 40330 }
  $1=="ellipse" && $2=="c000001" && $3==5 { n++
    if ($17 != 1) { print "not clamped: " $0; bad = 1 }
    if ($15/Es - 1 > 1e-9 || $15/Es - 1 < -1e-9 || $16/Eh - 1 > 1e-9 || $16/Eh - 1 < -1e-9) {
        print "moduli " $15 " " $16 " want " Es " " Eh; bad = 1 } }
  $1=="ellipse" && $2=="c000002" && $17 != 0 { print "c000002 clamped"; bad = 1 }
  END { if (n != 2) bad = 1; exit bad }' out.csv
set +e
seat-contact --moduli strict -i in2.csv > strict.csv 2> err
st=$?
set -e
[ $st -eq 65 ] || { echo "status $st"; exit 1; }
grep -q '^error,c000001,contact,.*strict' strict.csv
[ "$(grep -c "^ellipse,c000002" strict.csv)" -eq 6 ]
[ "$(grep -c '^ellipse,c000001' strict.csv)" -eq 0 ]
# the refusal's one stderr form (every stage): FILE:LINE of its case record
n=$(grep -n '^case,c000001,' in2.csv | cut -d: -f1)
[ "$(wc -l < err)" -eq 1 ] && grep -q "^seat-contact: in2.csv:$n: .*strict" err
