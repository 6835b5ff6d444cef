# The Sensomative backrest channels (fields 13-24) of the first three
# complete lines, the incomplete line 1 skipped and said so, the circuit
# label from field 32.
cd "$SEAT_DATASETS/recordings/sensomative_wheelchair/data/csv_files" || exit 1
seat-frames --layout "$TOP/datasets/sensors/sensomative-backrest.csv" \
    --label-field 32 --frames 1:3 user1_s1.csv | sed "s|$TOP|TOP|g"
