#!/usr/bin/env python3
"""derive.py - datasets/ansur2/ansur2.csv from the ANSUR II public release.

usage: python3 derive.py ANSUR_II_FEMALE_Public.csv ANSUR_II_MALE_Public.csv > ansur2.csv

Keeps, for every subject and in the files' order (women first), the subject
id, the sex (from the file: the female file gives "female", the male file
"male"; checked against the Gender column) and the eight dimensions the seat
model uses, with the survey's own column names and units (millimetres;
weightkg in tenths of a kilogram).  The male file is Latin-1 (one
Ethnicity cell, "M\xe9tis Creole"): both files are decoded as Latin-1, which
reads ASCII and Latin-1 alike, and the output is plain ASCII.  Column names
are matched case-insensitively (the id column is "subjectid" in the male
file and "SubjectId" in the female one).  Every kept cell must be a
non-negative integer; anything else stops with FILE:LINE: column: what.
"""
import csv
import sys

COLUMNS = ["stature", "weightkg", "sittingheight", "hipbreadthsitting",
           "buttockpopliteallength", "poplitealheight", "chestcircumference",
           "waistcircumference"]

HEADER = """\
## ANSUR II, the 2012 Anthropometric Survey of U.S. Army Personnel: per-subject public release (ANSUR_II_FEMALE_Public.csv, 1986 women; ANSUR_II_MALE_Public.csv, 4082 men; U.S. Army Natick Soldier RD&E Center, distributed by the OPEN Design Lab, Penn State). Report: Gordon C.C. et al. 2014, 2012 Anthropometric Survey of U.S. Army Personnel: Methods and Summary Statistics, NATICK/TR-15/007.
## Licence: a work of the U.S. Government (U.S. Army), not subject to copyright in the U.S. (17 U.S.C. 105): public domain. Cite the report above.
## Method: datasets/ansur2/derive.py keeps the subject id, the sex (from the file) and eight measured columns, unchanged, in the survey's own names and units: lengths, breadths, heights and circumferences in millimetres (integers); weightkg in TENTHS of a kilogram (815 = 81.5 kg). The programs convert to SI on load. Unweighted: one row per measured subject, no demographic weights.
"""


def die(msg):
    sys.exit("derive.py: " + msg)


def rows(path, sex):
    with open(path, newline="", encoding="latin-1") as f:
        r = csv.reader(f)
        head = [h.strip().lower() for h in next(r)]
        want = ["subjectid", "gender"] + COLUMNS
        for w in want:
            if w not in head:
                die("%s:1: column '%s' is missing" % (path, w))
        idx = [head.index(w) for w in want]
        for line, row in enumerate(r, start=2):
            if not row:
                continue
            cells = [row[i].strip() if i < len(row) else "" for i in idx]
            if cells[1].lower() != sex:
                die("%s:%d: Gender '%s' is not %s" % (path, line, cells[1], sex))
            for name, c in zip(["subjectid"] + COLUMNS, [cells[0]] + cells[2:]):
                if not c.isdigit():
                    die("%s:%d: column '%s': '%s' is not a non-negative "
                        "integer" % (path, line, name, c))
            yield [cells[0], sex] + cells[2:]


def main():
    if len(sys.argv) != 3:
        die("usage: derive.py FEMALE.csv MALE.csv")
    out = csv.writer(sys.stdout, lineterminator="\n")
    sys.stdout.write(HEADER)
    out.writerow(["subjectid", "sex"] + COLUMNS)
    for path, sex in ((sys.argv[1], "female"), (sys.argv[2], "male")):
        for row in rows(path, sex):
            out.writerow(row)


main()
