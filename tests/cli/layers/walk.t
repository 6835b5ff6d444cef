# The walk of a recline value through the layers, as README.md tables it
# (tests/tools/layer_walk.py): each function where the table says, each
# file in the layer the table says, each program's calls downward only.
# A table that moves a function into a layer above its caller fails; so
# does a row naming a function that is gone.
py=/usr/bin/python3
[ -x $py ] || { echo "no /usr/bin/python3"; exit 77; }
$py "$TOP/tests/tools/layer_walk.py" "$TOP" || exit 1
# the check itself fails on a walk that climbs: a formats row followed by
# an app row in the same program
mkdir -p bad/stages/cli bad/formats
cp "$TOP/Makefile" bad/
printf 'int cli_up(void);\nint cli_up(void) { return 0; }\n' > bad/stages/cli/up.c
printf 'int fmt_down(void);\nint fmt_down(void) { return 0; }\n' > bad/formats/down.c
printf 'int main(void) { return 0; }\n' > bad/formats/seat-x.c
cat > bad/README.md <<'MD'
#### The walk of a recline value

| program | called by | file | function | layer | what |
| --- | --- | --- | --- | --- | --- |
| seat-x | | `formats/seat-x.c` | `main` | main | a |
| seat-x | `main` | `formats/down.c` | `fmt_down` | formats | b |
| seat-x | `fmt_down` | `stages/cli/up.c` | `cli_up` | app | c |
| seat-x | `main` | `formats/down.c` | `fmt_down` | formats | d |
| seat-x | `main` | `formats/down.c` | `fmt_down` | formats | e |
| seat-x | `main` | `formats/down.c` | `fmt_down` | formats | f |
| seat-x | `main` | `formats/down.c` | `fmt_down` | formats | g |
| seat-x | `main` | `formats/down.c` | `fmt_down` | formats | h |
| seat-x | `main` | `formats/down.c` | `fmt_down` | formats | i |
| seat-x | `main` | `formats/down.c` | `fmt_down` | formats | j |

# next
MD
$py "$TOP/tests/tools/layer_walk.py" bad > bad.out
[ $? -eq 1 ] || { echo "FAIL: a climbing walk passed"; cat bad.out; exit 1; }
grep -q "cli_up (app) is above its caller fmt_down" bad.out ||
    { echo "FAIL: no climb reported"; cat bad.out; exit 1; }
exit 0
