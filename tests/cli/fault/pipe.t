# Issue 18's fault injection: seat-segment --recline 90:180:0.001 |
# seat-forces -o x.csv with the producer killed at a random point: exit 65
# naming the line and no x.csv, or exit 0 with whole cases; no temporary.
# Failures listed in ../hostile/pending.txt are known-failing.
command -v python3 >/dev/null || { echo "python3 is not installed"; exit 77; }
python3 "$TOP/tests/tools/fault.py" --pending "$CASE_DIR/../hostile/pending.txt" pipe
