# python.inc - sourced by tests/cli .t cases (as . "$TOP/tests/tools/python.inc").
# python_with [MODULE...]: print the first of python3 (as PATH finds it)
# and /usr/bin/python3 that imports every MODULE (with none: that is
# there at all); status 1, printing nothing, when none does.  The pyenv
# shim on PATH may lack h5py where the Debian python3 has it.
python_with() {
    mods=$(printf '%s, ' "$@")
    mods=${mods%, }
    for p in python3 /usr/bin/python3; do
        command -v "$p" >/dev/null 2>&1 || continue
        if [ -z "$mods" ] || "$p" -c "import $mods" 2>/dev/null; then
            echo "$p"
            return 0
        fi
    done
    return 1
}
