# Issue 18's hostile-input suite: valid streams, sensor files, an archive and
# a stress-strain file, mutated (truncation, bit flips, 1e308, -1e308,
# 1e-320, inf, nan, backquotes, $(...), quotes and newlines in fields and in
# file names; fixed seed) and every program run on them, then payloads in
# option values, output names and TMPDIR (tests/tools/hostile.py).  Each
# run: exit 0 or 64-78, no sanitizer report, no CANARY file (no command
# ran), nothing under the output's name after a failure, no temporary left,
# no inf/nan in the output.  Failures listed in pending.txt (another
# helper's pending fix) are shown as known-failing.  HOSTILE_COUNT (default
# 6 mutants per input) raises the count for long runs, HOSTILE_SEED the seed.
command -v python3 >/dev/null || { echo "python3 is not installed"; exit 77; }
python3 "$TOP/tests/tools/hostile.py" --pending "$CASE_DIR/pending.txt"
