#!/usr/bin/env python3
"""hostile.py - the hostile-input suite of issue 18 (tests/cli/hostile/).

    python3 tests/tools/hostile.py [--pending FILE] [--keep DIR]

Makes valid inputs (a stream from seat-segment | seat-forces | seat-contact,
the small sensor files of the fuzz corpus, an archive made by seat-convert,
a stress-strain file), mutates them with tests/tools/mutate.py (fixed seed:
HOSTILE_SEED, default 18; HOSTILE_COUNT mutants per input, default 6) and
runs every program on them, each in a fresh directory, some under hostile
file names; then passes shell and gnuplot payloads as option values, file
names and TMPDIR.  Every run must:
  status      exit 0 or 64..78 (no signal, no other status)
  hang        end within 30 s
  sanitizer   print no AddressSanitizer/UBSan/LeakSanitizer report
  canary      create no file CANARY (the payloads' command)
  final-name  leave nothing under the output's name when it fails
  leftover    leave no other file (a temporary) in its directory or TMPDIR
  non-finite  write no inf or nan into a CSV output or standard output
A failure names the check, the program, the input class, the mutation and
the command.  A failure matching a line "CHECK PROGRAM CLASS" of the
pending file (a pending fix by another helper; '*' matches any) is
reported as known-failing and does not fail the suite.  Exit 0: no other
failure.
"""
import argparse
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mutate  # noqa: E402

TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SAN_RE = re.compile(r"ERROR: (Address|Leak)Sanitizer|runtime error:|"
                    r"UndefinedBehaviorSanitizer|SUMMARY: \w+Sanitizer")
NONFINITE = {"inf", "+inf", "-inf", "infinity", "+infinity", "-infinity",
             "nan", "+nan", "-nan"}


def sh(cmd, **kw):
    return subprocess.run(cmd, check=True, stdout=subprocess.PIPE, **kw).stdout


def make_seeds(d):
    """{class: [(path, extra_args)]} of valid inputs, written into d."""
    seg = sh(["seat-segment", "--recline", "100,135"])
    frc = sh(["seat-forces"], input=seg)
    full = sh(["seat-contact"], input=frc)
    paths = {}
    for name, data in (("seg.csv", seg), ("frc.csv", frc),
                       ("stream.csv", full)):
        paths[name] = os.path.join(d, name)
        with open(paths[name], "wb") as f:
            f.write(data)
    arch = os.path.join(d, "stream.h5")
    sh(["seat-convert", "-i", paths["stream.csv"], "-o", arch])
    corpus = os.path.join(TOP, "tests", "fuzz", "corpus")
    sensors = [
        (os.path.join(corpus, "sensor_tekscan", "small-kpa.asf"), []),
        (os.path.join(corpus, "sensor_xsensor", "small.csv"), []),
        (os.path.join(corpus, "sensor_json", "small.json"), ["--pitch", "0.01"]),
        (os.path.join(corpus, "sensor_matrix", "two-frames.csv"), ["--pitch", "0.01"]),
        (os.path.join(TOP, "tests", "cli", "compare", "frame.csv"), ["--pitch", "0.01"]),
    ]
    return {
        "segment-stream": [(paths["seg.csv"], [])],
        "forces-stream": [(paths["frc.csv"], [])],
        "stream": [(paths["stream.csv"], [])],
        "archive": [(arch, [])],
        "sensor": sensors,
        "stress-strain": [(os.path.join(TOP, "tests", "cli", "material",
                                        "foam-test.csv"), [])],
    }, paths["stream.csv"]


# class -> command templates: IN the input, OUT the output name, X the
# seed's extra arguments, STREAM a valid stream
COMMANDS = {
    "segment-stream": [["seat-forces", "-i", "IN", "-o", "OUT.csv"],
                       ["seat-forces", "-i", "IN"]],
    "forces-stream": [["seat-contact", "-i", "IN", "-o", "OUT.csv"]],
    "stream": [["seat-map", "--ascii", "-i", "IN"],
               ["seat-map", "--png", "OUT.png", "-i", "IN"],
               ["seat-map", "-o", "OUT.h5", "-i", "IN"],
               ["seat-compare", "--sensor", "FRAME", "--pitch", "0.01",
                "-i", "IN", "-o", "OUT.csv"],
               ["seat-pipeline", "ingest", "-i", "IN", "-o", "OUT.h5"],
               ["seat-convert", "-i", "IN", "-o", "OUT.h5"]],
    "archive": [["seat-convert", "-i", "IN", "-o", "OUT.csv"],
                ["seat-forces", "-i", "IN"],
                ["seat-pipeline", "merge", "-o", "OUT.h5", "IN"]],
    "sensor": [["seat-frames", "X", "-o", "OUT.csv", "IN"],
               ["seat-frames", "X", "--ascii", "IN"],
               ["seat-compare", "--sensor", "IN", "X", "--show", "-i",
                "STREAM"],
               ["seat-tui", "--dump", "--sensor", "IN"]],
    "stress-strain": [["seat-material", "-i", "IN", "-o", "OUT.csv"],
                      ["seat-material", "-i", "IN", "--png", "OUT.png"]],
}


def payload_runs(stream, material):
    """(class, mutation, argv, out, env, inputs) of payloads in options,
    output names and TMPDIR; inputs are (name, source) copied in."""
    runs = []
    for p in mutate.NAMES:
        png = p + ".png"
        runs.append(("option", "title+png-name", ["seat-map", "--png", png,
                     "--title", p, "-i", stream], png, {}, []))
        runs.append(("option", "case", ["seat-map", "--ascii", "--case", p,
                     "-i", stream], None, {}, []))
        runs.append(("option", "posture", ["seat-segment", "--posture", p],
                     None, {}, []))
        runs.append(("option", "material-name+png", ["seat-material", "-i",
                     p + ".csv", "--png", png], png, {},
                     [(p + ".csv", material)]))
        runs.append(("option", "png-in-tmpdir", ["seat-map", "--png", "m.png",
                     "-i", stream], "m.png", {"TMPDIR": p}, []))
    return runs


def is_nonfinite_text(text):
    for line in text.splitlines():
        if line.startswith("#"):
            continue
        for field in re.split(r"[,\s|]+", line):
            if field.strip().strip('"').lower() in NONFINITE:
                return line
    return None


def run_one(argv, out, env_extra, inputs, timeout=30):
    """Run argv in a fresh directory; returns the failed checks."""
    d = tempfile.mkdtemp(prefix="hostile-")
    try:
        for name, src in inputs:
            shutil.copyfile(src, os.path.join(d, name))
        tmpdir = os.path.join(d, env_extra.get("TMPDIR", "tmp"))
        os.mkdir(tmpdir)
        env = dict(os.environ, TMPDIR=tmpdir)
        env.setdefault("ASAN_OPTIONS", "detect_leaks=1")
        fails = []
        try:
            p = subprocess.run(argv, cwd=d, env=env, stdin=subprocess.DEVNULL,
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               timeout=timeout)
        except subprocess.TimeoutExpired:
            return [("hang", "no end in %d s" % timeout)]
        rc = p.returncode
        err = p.stderr.decode("utf-8", "replace")
        if not (rc == 0 or 64 <= rc <= 78):
            fails.append(("status", "exit %s%s" % (
                rc, " (signal %d)" % -rc if rc < 0 else "")))
        if SAN_RE.search(err):
            fails.append(("sanitizer", SAN_RE.search(err).group()))
        allowed = {n for n, _ in inputs} | {os.path.basename(tmpdir)}
        if rc == 0 and out:
            allowed.add(out)
        for root, dirs, files in os.walk(d):
            for f in files + dirs:
                rel = os.path.relpath(os.path.join(root, f), d)
                if f == mutate.CANARY:
                    fails.append(("canary", "a command ran: %r" % rel))
                elif rel not in allowed:
                    fails.append(("final-name" if out and rel == out else
                                  "leftover", "%r left after exit %d" %
                                  (rel, rc)))
        texts = [p.stdout.decode("utf-8", "replace")]
        if rc == 0 and out and out.endswith(".csv") and \
                os.path.isfile(os.path.join(d, out)):
            with open(os.path.join(d, out), encoding="utf-8",
                      errors="replace") as f:
                texts.append(f.read())
        for t in texts:
            bad = is_nonfinite_text(t)
            if bad:
                fails.append(("non-finite", bad[:120]))
                break
        if fails:
            fails.append(("stderr", err.strip()[-300:]))
        return fails
    finally:
        shutil.rmtree(d, ignore_errors=True)


def load_pending(path):
    out = []
    if path and os.path.exists(path):
        with open(path) as f:
            for line in f:
                w = line.split("#")[0].split()
                if len(w) >= 3:
                    out.append(tuple(w[:3]))
    return out


def pending_match(pending, check, prog, cls):
    for c, p, k in pending:
        if c in ("*", check) and p in ("*", prog) and k in ("*", cls):
            return True
    return False


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--pending")
    ap.add_argument("--keep", help="copy failing inputs here")
    a = ap.parse_args()
    seed = int(os.environ.get("HOSTILE_SEED", "18"))
    count = int(os.environ.get("HOSTILE_COUNT", "6"))
    rng = random.Random(seed)
    pending = load_pending(a.pending)
    work = tempfile.mkdtemp(prefix="hostile-seeds-")
    seeds, stream = make_seeds(work)
    frame = os.path.join(TOP, "tests", "cli", "compare", "frame.csv")
    material = seeds["stress-strain"][0][0]

    runs = []  # (class, mutation, argv, out, env, inputs)
    n = 0
    for cls, files in seeds.items():
        for path, extra in files:
            with open(path, "rb") as f:
                data = f.read()
            text = not data.startswith(b"\x89HDF")
            base = os.path.basename(path)
            for kind, blob in mutate.mutants(data, rng, count, text):
                n += 1
                name = mutate.hostile_name(rng, base) if rng.random() < 0.3 \
                    else base
                mpath = os.path.join(work, "m%d-%s" % (n, base))
                with open(mpath, "wb") as f:
                    f.write(blob)
                for tpl in COMMANDS[cls]:
                    argv, out = [], None
                    for w in tpl:
                        if w == "X":
                            argv += extra
                        elif w == "IN":
                            argv.append(name)
                        elif w.startswith("OUT"):
                            out = "out" + w[3:]
                            argv.append(out)
                        elif w == "STREAM":
                            argv.append(stream)
                        elif w == "FRAME":
                            argv.append(frame)
                        else:
                            argv.append(w)
                    runs.append((cls, kind, argv, out, {}, [(name, mpath)]))
    runs += payload_runs(stream, material)

    failed = known = 0
    for i, (cls, kind, argv, out, env, inputs) in enumerate(runs):
        fails = run_one(argv, out, env, inputs)
        checks = [f for f in fails if f[0] != "stderr"]
        if not checks:
            continue
        prog = argv[0]
        new = [c for c in checks if not pending_match(pending, c[0], prog, cls)]
        tag = "FAIL" if new else "known-failing"
        for c in checks:
            mark = "" if c in new else " (pending.txt)"
            print("%s %s: %s on %s input, %s: %s%s" % (
                tag, c[0], prog, cls, kind, c[1], mark))
        print("    run %d (HOSTILE_SEED=%d HOSTILE_COUNT=%d): %r%s" % (
            i, seed, count, argv, " env %r" % env if env else ""))
        err = [f for f in fails if f[0] == "stderr"]
        if err and err[0][1]:
            print("    stderr: " + err[0][1].replace("\n", "\n    stderr: "))
        if a.keep:
            os.makedirs(a.keep, exist_ok=True)
            for name, src in inputs:
                shutil.copyfile(src, os.path.join(a.keep, "run%d-%s" % (
                    i, name.replace("/", "_"))))
        if new:
            failed += 1
        else:
            known += 1
    shutil.rmtree(work, ignore_errors=True)
    print("hostile: %d runs, %d failed, %d known-failing (pending)" % (
        len(runs), failed, known))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
