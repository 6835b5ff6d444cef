#!/usr/bin/python3
"""The walk of a recline value (README.md, "The walk of a recline value"):
every row's function or bound is defined in the file it names, the file is
in the layer it names (the Makefile's LAYER_DIRS_*; a seat-*.c file is a
program's main), each program's walk starts at its main, each caller is a
row above in the same program, and a call by name (not "(pointer)") never
goes to a layer above its caller's.  Exit 1 with the rows that break it."""
import os
import re
import sys

RANK = {"foundation": 0, "formats": 1, "stages": 2, "app": 3, "main": 4}


def layer_dirs(top):
    text = open(os.path.join(top, "Makefile")).read()
    dirs = {}
    for name in ("foundation", "formats", "app"):
        m = re.search(r"^LAYER_DIRS_%s\s*=\s*(.*)$" % name, text, re.M)
        dirs[name] = m.group(1).split()
    return dirs


def layer_of(path, dirs):
    if re.match(r"seat-[a-z0-9-]+\.c$", os.path.basename(path)):
        return "main"
    folder = os.path.dirname(path)
    for name in ("foundation", "formats", "app"):
        if folder in dirs[name]:
            return name
    if folder.startswith("stages/"):
        return "stages"
    return "none"


def defines(path, name):
    text = open(path).read()
    return (re.search(r"^#define %s\b" % re.escape(name), text, re.M) or
            re.search(r"^[A-Za-z_].*\b%s\(" % re.escape(name), text, re.M))


def rows(readme):
    text = open(readme).read()
    start = text.index("#### The walk of a recline value")
    end = text.find("\n#", start + 10)
    out = []
    for line in text[start:end].splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 6 and cells[2].startswith("`"):
            out.append([c.strip("`") for c in cells[:5]])
    return out


def main():
    top = sys.argv[1]
    dirs = layer_dirs(top)
    walk = rows(os.path.join(top, "README.md"))
    bad = []
    if len(walk) < 10:
        bad.append("only %d rows" % len(walk))
    prev_prog, seen = None, {}
    for prog, caller, path, func, stated in walk:
        full = os.path.join(top, path)
        if not os.path.isfile(full):
            bad.append("%s: no such file" % path)
            continue
        if not defines(full, func):
            bad.append("%s: %s is not defined there" % (path, func))
        actual = layer_of(path, dirs)
        if actual != stated:
            bad.append("%s: in layer %s, the table says %s" %
                       (path, actual, stated))
        rank = RANK.get(stated, -1)
        if prog != prev_prog:
            seen = {}
            if stated != "main" or caller != "":
                bad.append("%s: its walk starts in %s, not main" %
                           (prog, stated))
        else:
            pointer = caller.endswith("(pointer)")
            name = caller.replace("(pointer)", "").strip().strip("`")
            if name not in seen:
                bad.append("%s: %s: its caller %s is no row above" %
                           (prog, func, name or "(none)"))
            elif not pointer and rank > seen[name]:
                bad.append("%s: %s (%s) is above its caller %s" %
                           (prog, func, stated, name))
        seen[func] = rank
        prev_prog = prog
    for b in bad:
        print("FAIL", b)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
