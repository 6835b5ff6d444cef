# The metric records and the --show maps for the hand-built stream and
# frame 1 of frame.csv, raw counts this time (no --units): the _raw columns
# and gain_raw_per_Pa are filled, the _Pa ones and the relative errors are
# empty.  Numbers rounded to 6 digits.
cd "$CASE_DIR" && seat-compare --sensor frame.csv --pitch 0.02 --v0 0 \
    --roi 0.08:0.2 --frames 1 --show -i lumbar.csv |
    awk -F, -v OFS=, '/^metric/{for(i=7;i<=NF;i++) if ($i ~ /^[-+.0-9]/) $i = sprintf("%.6g", $i)} {print}'
