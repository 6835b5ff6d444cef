#!/usr/bin/env python3
"""readme_examples.py - every command of README.md's ```sh blocks, as a test.

The commands run in README order in one shell session (bash, with
pipefail: a failing stage of a pipeline fails the example), in a fresh
temporary folder that holds a link `datasets` to the repository's datasets,
so an example reads bundled data as `datasets/...` and may use what an
earlier example made; $BIN (else bin/) comes first in PATH, SEAT_DATASETS
names the tree's datasets, standard input is /dev/null.
A command is a line of a ```sh block, with the lines that continue it (a
trailing backslash, pipe, && or ||, an open quote, or a here-document up to
its end line); comment lines are skipped.  It must exit 0, or N when its
last line ends with `# exit N`; and an example that names a file nobody
made fails whatever its status (its standard error says "No such file").
A command shown in an indented code block instead (a block whose first line
starts `seat-NAME `, `make` or `$ `, and that has no `[` of a synopsis;
each run of lines between blank lines on its own)
fails: it would not be tested; put it in a ```sh block.
The commands SKIP names (interactive, or build targets that make test
itself or CI runs) are listed, with the reason, and not run.

Prints one line per command ("ok README.md:LINE ..." or "FAIL ..."), then
"N passed, N failed" (commands); exits 1 when one failed.  tests/run takes
it like a unit-test binary.  Usage: readme_examples.py [README.md]
"""
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile

TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

# (pattern matched against the whole command, reason it is not run)
SKIP = [
    (r"^seat-tui(?!.*--(dump|bench))\b", "interactive: needs a terminal and a person at the keys (tests/cli/tui drives it in tmux)"),
    (r"^make( |$)", "a build target of the clone itself: make test runs the tests, CI (.ci/run) runs make test and make asan, tests/cli/pipeline/paper.t runs make run's command"),
    (r"^parallel -S ", "needs ssh access to other machines (host1, host2, host3)"),
]

EXIT_RE = re.compile(r"#\s*exit\s+(\d+)\s*$")
HEREDOC_RE = re.compile(r"<<-?\s*['\"]?([A-Za-z_][A-Za-z_0-9]*)['\"]?")
MISSING_RE = re.compile(r"No such file or directory|no recording there")


def open_quote(text):
    """True if text leaves a quote open (the command continues)."""
    try:
        shlex.split(text, comments=True)
        return False
    except ValueError:
        return True


def commands(path):
    """[(line, text, want)] of every ```sh block of path."""
    out = []
    lines = open(path, encoding="utf-8").read().split("\n")
    in_sh = in_other = False
    cur, start, heredoc = [], 0, None
    for n, line in enumerate(lines, 1):
        fence = line.strip().startswith("```")
        if not in_sh and not in_other:
            if fence:
                info = line.strip()[3:].strip()
                in_sh = info in ("sh", "shell")
                in_other = not in_sh
            continue
        if fence:
            if in_sh and cur:
                out.append((start, "\n".join(cur)))
            in_sh = in_other = False
            cur = []
            continue
        if in_other:
            continue
        if not cur:
            if line.strip() == "" or line.lstrip().startswith("#"):
                continue
            start = n
        cur.append(line)
        if heredoc is not None:
            if line.strip() == heredoc:
                heredoc = None
                out.append((start, "\n".join(cur)))
                cur = []
            continue
        m = HEREDOC_RE.search(line)
        if m:
            heredoc = m.group(1)
            continue
        joined = "\n".join(cur)
        body = re.sub(r"\s+#[^'\"]*$", "", line.rstrip())
        if (body.endswith("\\") or body.endswith("|") or body.endswith("&&")
                or body.endswith("||") or open_quote(joined)):
            continue
        out.append((start, joined))
        cur = []
    result = []
    for start, text in out:
        m = EXIT_RE.search(text.split("\n")[-1])
        result.append((start, text, int(m.group(1)) if m else 0))
    return result


CMD_RE = re.compile(r"^(\$ |make( |$)|seat-[a-z]+( |$))")


def unfenced(path):
    """[(line, first line)] of indented code blocks that show a command."""
    out = []
    lines = open(path, encoding="utf-8").read().split("\n")
    fenced = False
    n = 0
    while n < len(lines):
        line = lines[n]
        if line.strip().startswith("```"):
            fenced = not fenced
        elif (not fenced and line.startswith("    ") and line.strip()
              and (n == 0 or lines[n - 1].strip() == "")):
            # each run of non-blank lines of the block on its own
            para, first = [], n + 1
            while n < len(lines) and (lines[n].startswith("    ") or not lines[n].strip()):
                if lines[n].strip():
                    if not para:
                        first = n + 1
                    para.append(lines[n][4:])
                if para and (n + 1 == len(lines) or not lines[n + 1].strip()):
                    if CMD_RE.match(para[0]) and not any("[" in p for p in para):
                        out.append((first, para[0]))
                    para = []
                n += 1
            continue
        n += 1
    return out


def skip_reason(text):
    for pat, why in SKIP:
        if re.search(pat, text.strip()):
            return why
    return None


def main():
    readme = sys.argv[1] if len(sys.argv) > 1 else os.path.join(TOP, "README.md")
    name = os.path.basename(readme)
    cmds = commands(readme)
    work = tempfile.mkdtemp(prefix="readme-examples.")
    try:
        os.symlink(os.path.join(TOP, "datasets"), os.path.join(work, "datasets"))
        script = ["cd %s || exit 70" % shlex.quote(work)]
        run = []
        for k, (line, text, want) in enumerate(cmds):
            why = skip_reason(text)
            if why:
                print("not run %s:%d (%s): %s" % (name, line, why, text.split("\n")[0]))
                continue
            run.append((k, line, text, want))
            script.append("{\n%s\n} </dev/null >.out.%d 2>.err.%d\necho \"@@ %d $?\" >>.status"
                          % (text, k, k, k))
        env = dict(os.environ)
        bindir = os.environ.get("BIN") or os.path.join(TOP, "bin")
        env["PATH"] = bindir + os.pathsep + env.get("PATH", "")
        env["LC_ALL"] = "C"
        # the tree's datasets, also for programs built elsewhere (make asan)
        env["SEAT_DATASETS"] = os.path.join(TOP, "datasets")
        status_file = os.path.join(work, ".status")
        open(status_file, "w").close()
        subprocess.run(["bash", "-o", "pipefail", "-c", "\n".join(script) + "\n"], env=env,
                       stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                       stderr=subprocess.DEVNULL)
        got = {}
        for l in open(status_file):
            parts = l.split()
            if len(parts) == 3 and parts[0] == "@@":
                got[int(parts[1])] = int(parts[2])
        passed = failed = 0
        for k, line, text, want in run:
            first = text.split("\n")[0]
            st = got.get(k)
            errp = os.path.join(work, ".err.%d" % k)
            missing = [l for l in open(errp, errors="replace")
                       if MISSING_RE.search(l)] if os.path.exists(errp) else []
            if st == want and not missing:
                passed += 1
                print("ok   %s:%d %s" % (name, line, first))
                continue
            failed += 1
            print("FAIL %s:%d exit %s, want %d%s: %s" %
                  (name, line, "none (the shell stopped)" if st is None else st, want,
                   ", and it names a file that is not there" if missing else "", first))
            for stream in ("err", "out"):
                p = os.path.join(work, ".%s.%d" % (stream, k))
                if os.path.exists(p):
                    tail = open(p, errors="replace").read().splitlines()[-5:]
                    for t in tail:
                        print("    %s: %s" % (stream, t))
        for line, first in unfenced(readme):
            failed += 1
            print("FAIL %s:%d a command in an indented block, so not tested: "
                  "put it in a ```sh block (or ```text if it is output): %s"
                  % (name, line, first))
        print("%d passed, %d failed" % (passed, failed))
        return 1 if failed else 0
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
