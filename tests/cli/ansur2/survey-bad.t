# A malformed survey table is refused with FILE:LINE: column, status 65,
# and nothing written; derive.py reads the raw release's Latin-1 and names
# a missing column.
bad() { # SED-EXPR WANT
    rm -rf d; cp -R "$SEAT_DATASETS" d
    sed -i "$1" d/ansur2/ansur2.csv
    seat-segment --datasets d --body male-p50 > out.csv 2> err.txt; st=$?
    [ $st = 65 ] || { echo "$1: status $st"; cat err.txt; exit 1; }
    [ -s out.csv ] && { echo "$1: output written"; exit 1; }
    grep -q "$2" err.txt || { echo "$1: message"; cat err.txt; exit 1; }
}
bad 's/,poplitealheight,/,popheight,/' "ansur2.csv:[0-9]*: required column 'poplitealheight' is missing"
bad '5s/^10037,female,1560,/10037,female,15x0,/' "ansur2.csv:5: column 'stature': '15x0' is not a number"
bad '6s/,female,/,f\xe9male,/' "ansur2.csv:6: column 'sex': byte 0xe9 is not ASCII"
bad '7s/,female,/,other,/' "ansur2.csv:7: column 'sex': not female or male"
bad '8s/^\([0-9]*\),female,[0-9]*,/\1,female,,/' "ansur2.csv:8: column 'stature': missing value"
# no men: the male percentile bodies cannot be computed
rm -rf d; cp -R "$SEAT_DATASETS" d
sed -i '/,male,/d' d/ansur2/ansur2.csv
seat-segment --datasets d --population ansur2:male > out.csv 2> err.txt; st=$?
[ $st = 65 ] && [ ! -s out.csv ] && grep -q "no survey subjects for 'male-p50'" err.txt ||
    { echo "no men: status $st"; cat err.txt; exit 1; }
# seat-pipeline says the same
rm -rf d; cp -R "$SEAT_DATASETS" d
sed -i '5s/^10037,female,1560,/10037,female,15x0,/' d/ansur2/ansur2.csv
seat-pipeline --datasets d --population ansur2 -o p.h5 2> err.txt; st=$?
[ $st = 65 ] || { echo "pipeline status $st"; exit 1; }
[ -e p.h5 ] && { echo "pipeline archive written"; exit 1; }
grep -q "ansur2.csv:5: column 'stature'" err.txt || { cat err.txt; exit 1; }
# derive.py: a Latin-1 cell in a column it drops; ids as the two files name them
command -v python3 >/dev/null 2>&1 || exit 0
cols="stature,weightkg,sittingheight,hipbreadthsitting,buttockpopliteallength,poplitealheight,chestcircumference,waistcircumference"
printf 'SubjectId,%s,Gender,Ethnicity\r\n20001,1600,600,830,390,480,400,900,800,Female,x\r\n' "$cols" > f.csv
printf 'subjectid,%s,Gender,Ethnicity\r\n10001,1800,850,930,370,520,450,1050,950,Male,M\351tis Creole\r\n' "$cols" > m.csv
python3 "$SEAT_DATASETS/ansur2/derive.py" f.csv m.csv > t.csv || exit 1
LC_ALL=C grep -q "$(printf '[\200-\377]')" t.csv && { echo "derive.py wrote non-ASCII"; exit 1; }
grep -qx '20001,female,1600,600,830,390,480,400,900,800' t.csv || { cat t.csv; exit 1; }
grep -qx '10001,male,1800,850,930,370,520,450,1050,950' t.csv || { cat t.csv; exit 1; }
mkdir -p d2/ansur2 && cp t.csv d2/ansur2/ansur2.csv
sed 's/,Ethnicity/,Ethnicit/; s/,poplitealheight,/,popliteal,/' m.csv > m2.csv
python3 "$SEAT_DATASETS/ansur2/derive.py" f.csv m2.csv > t2.csv 2> err.txt && exit 1
grep -q "m2.csv:1: column 'poplitealheight' is missing" err.txt || { cat err.txt; exit 1; }
exit 0
