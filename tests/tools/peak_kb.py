"""peak_kb.py - the peak resident memory of one command, for the memory
cases (convert/big-roundtrip.t, frames/lazy-memory.t).  Import it (with
$TOP/tests/tools on sys.path) and call peak_kb(["prog", "arg", ...]); its
stdout is discarded, a non-zero exit raises."""
import subprocess
import sys


def peak_kb(args):
    """ru_maxrss in kB of the one child waited for since the last call: run
    each in its own python child so the maximum is that command's own."""
    code = ("import resource,subprocess,sys;"
            "subprocess.run(sys.argv[1:],check=True,stdout=subprocess.DEVNULL);"
            "print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)")
    out = subprocess.run([sys.executable, "-c", code] + args, check=True,
                         capture_output=True, text=True).stdout
    return int(out.split()[-1])
