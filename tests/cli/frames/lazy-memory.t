# Frames are read lazily: seat-frames on a matrix file of 20 000 frames of
# 32 x 32 cells (60 MB of text, 160 MB as doubles) needs no more
# memory than on one of 2 000 frames, give or take the index of byte
# offsets (24 bytes a frame, under 1 MB).  Peak RSS through python3.
. "$TOP/tests/tools/python.inc"
py=$(python_with) || { echo "no python3"; exit 77; }
gen() { awk -v n="$1" 'BEGIN{for(f=0;f<n;f++){for(r=0;r<32;r++){l="";for(c=0;c<32;c++)l=l (c?",":"") ((f+r*c)%97); print l} print ""}}'; }
gen 2000 > small.csv
gen 20000 > big.csv
"$py" - <<'PY' || exit 1
import os, sys
sys.path.insert(0, os.path.join(os.environ["TOP"], "tests", "tools"))
from peak_kb import peak_kb  # noqa: E402 (tests/tools/peak_kb.py)
a = peak_kb(["seat-frames", "--pitch", "0.01", "small.csv"])
b = peak_kb(["seat-frames", "--pitch", "0.01", "big.csv"])
print("peak RSS kB: 2000 frames %d, 20000 frames %d" % (a, b))
sys.exit(0 if b < a + 4096 else 1)
PY
