#!/usr/bin/env python3
"""mutate.py - hostile variants of valid input files (issue 18).

    python3 tests/tools/mutate.py [--seed N] [--count K] -o DIR FILE...

writes K mutants of each FILE into DIR (named KIND-N-BASENAME) and prints
one line per mutant: the mutation, then the file.  The same seed gives the
same mutants.  tests/tools/hostile.py uses mutants() directly.

Mutations: truncation at a random byte, bit flips, a field replaced by a
huge, tiny or non-finite number (1e308, -1e308, 1e-320, inf, nan), a string
field replaced by shell and gnuplot payloads (backquotes, $(...), quotes,
a newline), and a hostile file name for the result.  A payload, if it were
ever run by a shell or by gnuplot, creates the file CANARY in the current
directory (or writes to it): its appearance means a command ran.
"""
import argparse
import os
import random
import re

CANARY = "CANARY"

# Each of these creates CANARY if a shell or gnuplot ever runs it.
PAYLOADS = [
    "`touch %s`" % CANARY,
    "$(touch %s)" % CANARY,
    "x;touch %s;" % CANARY,
    "x\"; system(\"touch %s\"); \"" % CANARY,
    "x'; system('touch %s'); '" % CANARY,
    "\"`touch %s`\"" % CANARY,
    "a\nb",
    "a\"b",
    "a'b",
    "\\",
    "x|touch %s" % CANARY,
]
NUMBERS = ["1e308", "-1e308", "1e-320", "inf", "-inf", "nan", "NaN",
           "1e999", "0x10", "-0", "4.9e-324"]
# file names: the same payloads, with no '/' and no NUL
NAMES = ["`touch %s`" % CANARY, "$(touch %s)" % CANARY, "a'b", "a\"b",
         "a\nb", " lead", "-dash", "x;touch %s" % CANARY]

NUM_RE = re.compile(rb"^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$")


def _fields(data):
    """(start, end, is_number) of every comma/newline separated field."""
    out = []
    for m in re.finditer(rb"[^,\n\r]+", data):
        out.append((m.start(), m.end(), bool(NUM_RE.match(m.group()))))
    return out


def truncate(data, rng):
    return "truncate", data[:rng.randrange(len(data))] if data else data


def bitflip(data, rng):
    b = bytearray(data)
    for _ in range(rng.randint(1, 4)):
        if b:
            i = rng.randrange(len(b))
            b[i] ^= 1 << rng.randrange(8)
    return "bitflip", bytes(b)


def number(data, rng):
    f = [x for x in _fields(data) if x[2] and not data[:x[0]].endswith(b"#")]
    if not f:
        return bitflip(data, rng)
    s, e, _ = rng.choice(f)
    v = rng.choice(NUMBERS)
    return "number:" + v, data[:s] + v.encode() + data[e:]


def string(data, rng):
    f = [x for x in _fields(data) if not x[2]]
    # not the record kind at the start of a line: a payload in a value
    f = [x for x in f if x[0] > 0 and data[x[0] - 1:x[0]] == b","] or f
    if not f:
        return bitflip(data, rng)
    s, e, _ = rng.choice(f)
    p = rng.choice(PAYLOADS)
    quoted = '"' + p.replace('"', '""') + '"' if rng.random() < 0.5 else p
    return "string:" + repr(p), data[:s] + quoted.encode() + data[e:]


MUTATIONS = [truncate, bitflip, number, number, string, string]


def mutants(data, rng, count, text=True):
    """count (mutation, bytes) pairs; text=False: no field mutations."""
    out = []
    for _ in range(count):
        m = rng.choice(MUTATIONS if text else [truncate, bitflip])
        out.append(m(data, rng))
    return out


def hostile_name(rng, base):
    """A file name with a payload in it, ending like base."""
    return rng.choice(NAMES) + "-" + base


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seed", type=int, default=18)
    ap.add_argument("--count", type=int, default=10)
    ap.add_argument("-o", "--out", required=True)
    ap.add_argument("files", nargs="+")
    a = ap.parse_args()
    rng = random.Random(a.seed)
    os.makedirs(a.out, exist_ok=True)
    for path in a.files:
        with open(path, "rb") as f:
            data = f.read()
        text = not data.startswith(b"\x89HDF")
        for i, (kind, b) in enumerate(mutants(data, rng, a.count, text)):
            name = os.path.join(a.out, "%s-%d-%s" % (kind.split(":")[0], i,
                                                     os.path.basename(path)))
            with open(name, "wb") as f:
                f.write(b)
            print(kind, name, sep="\t")


if __name__ == "__main__":
    main()
