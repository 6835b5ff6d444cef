# Issue 18's fault injection: every writer onto a full disk (a 64 KiB tmpfs,
# else ulimit -f) and onto /dev/full exits 74 naming the output, with nothing
# under the output's name and no temporary left (tests/tools/fault.py).
# Failures listed in ../hostile/pending.txt are known-failing.
command -v python3 >/dev/null || { echo "python3 is not installed"; exit 77; }
python3 "$TOP/tests/tools/fault.py" --pending "$CASE_DIR/../hostile/pending.txt" disk
