# tests/tools/readme_examples.py on a small README of known examples: the
# ones that should pass pass, the ones that should fail fail (a wrong status,
# a failing first stage of a pipeline, a file nobody made), a here-document
# and a continued line are one command each, `# exit N` sets the status
# wanted, earlier examples' files and variables are there for later ones,
# text blocks do not run, the skip list's commands are listed, not run,
# and a command in an indented block fails (a synopsis does not).
q='```'
cat > README.md <<END
# demo

${q}sh
echo one > made.txt            # makes a file for the next example
cat made.txt
V=two
test "\$V" = two
false                          # exit 1
cat > here.txt <<'DOC'
a line
DOC
grep -q 'a line' here.txt &&
  test -s made.txt
seat-segment --recline 135 |
  seat-forces > /dev/null
seat-tui
${q}

${q}
this is not run: false
${q}

${q}sh
true                           # exit 3
false | cat
cat never-made.txt || true
${q}

    seat-segment [--recline LIST]

    seat-segment --recline 120
END
python3 "$TOP/tests/tools/readme_examples.py" README.md > out.txt; st=$?
cat out.txt
[ "$st" = 1 ] || { echo "status $st, want 1"; exit 1; }
tail -n 1 out.txt | grep -qx '8 passed, 4 failed' || { echo "want 8 passed, 4 failed"; exit 1; }
for l in 4 5 6 7 8 9 12 14; do
    grep -q "^ok   README.md:$l " out.txt || { echo "line $l did not pass"; exit 1; }
done
for l in 24 25 26 31; do
    grep -q "^FAIL README.md:$l " out.txt || { echo "line $l did not fail"; exit 1; }
done
grep -q '^not run README.md:16 (interactive' out.txt || { echo "seat-tui not listed as not run"; exit 1; }
grep -q 'this is not run' out.txt && { echo "a text block ran"; exit 1; }
grep -q '^FAIL README.md:26 .*names a file that is not there' out.txt || { echo "missing file not named"; exit 1; }
grep -q '^FAIL README.md:31 a command in an indented block' out.txt || { echo "indented command not failed"; exit 1; }
grep -q 'README.md:29' out.txt && { echo "a synopsis was taken for a command"; exit 1; }
exit 0
