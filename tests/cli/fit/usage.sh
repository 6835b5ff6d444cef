# Usage errors (64, nothing on stdout), a missing sensor file (66), a ROI
# without sensors (65).
seat-fit < /dev/null; echo "status $?"
seat-fit --sensor x.csv --fit lean < /dev/null; echo "status $?"
seat-fit --sensor x.csv --tilt-range 0.8:0.2 < /dev/null; echo "status $?"
seat-fit --sensor x.csv --recline-range 80:170 < /dev/null; echo "status $?"
seat-fit --sensor x.csv --postures normal,crouched < /dev/null; echo "status $?"
seat-fit --sensor x.csv --recline 100,120 < /dev/null; echo "status $?"
seat-fit --sensor x.csv --bogus < /dev/null; echo "status $?"
seat-fit --sensor no-such.csv < /dev/null; echo "status $?"
L="$TOP/datasets/sensors/sensomative-backrest.csv"
W="$SEAT_DATASETS/recordings/sensomative_wheelchair/data/csv_files"
cd "$W" && seat-fit --sensor user3_s1.csv --layout "$L" --roi 1:2 < /dev/null; echo "status $?"
seat-fit --sensor user3_s1.csv --layout "$L" --frames 5000:6000 < /dev/null; echo "status $?"
