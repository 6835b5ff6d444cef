# Issue 18's fault injection: SIGINT, SIGTERM, SIGHUP and SIGPIPE at a random
# point (fixed seed) of long runs of seat-pipeline (in process and
# --via-pipes), seat-segment -o and seat-convert -o: ended by the signal or
# with 64..78, nothing under the final name, no temporary left.
# Failures listed in ../hostile/pending.txt are known-failing.
command -v python3 >/dev/null || { echo "python3 is not installed"; exit 77; }
python3 "$TOP/tests/tools/fault.py" --pending "$CASE_DIR/../hostile/pending.txt" signal
