# tests/run and tests/unit/check.h on a small tree of known cases: a unit
# binary built on check.h with a passing and a failing RUN() case and a
# failed check outside any case counts 1 passed, 2 failed cases and its
# checks on their own line; a golden .sh and a .t that exit 77 are skips,
# named with the last line of their output, never failures; a golden case
# that matches passes, a .t that exits 1 fails; the closing line counts
# cases.
mkdir -p t/tests/cli/g t/bin
cp "$TOP/tests/run" t/tests/run
cat > u.c <<'END'
#include "check.h"
static void good(void) { CHECK(1 + 1 == 2); CHECK_NEAR(0.1 + 0.2, 0.3, 0, 1e-15); }
static void bad(int x) { CHECK(x == 1); CHECK(x == 2); CHECK(x == 3); }
int main(void)
{
    RUN(good());
    RUN(bad(1));
    CHECK(0);
    return check_done();
}
END
cc -std=c11 -I"$TOP/tests/unit" -o t/u u.c -lm || { echo "cannot build u.c"; exit 1; }
t/u > u.out; st=$?
[ "$st" = 1 ] || { echo "u exited $st, want 1"; exit 1; }
tail -n 2 u.out | head -n 1 | grep -qx 'checks: 3 passed, 3 failed' || { cat u.out; echo "checks line"; exit 1; }
tail -n 1 u.out | grep -qx '1 passed, 2 failed' || { cat u.out; echo "cases line"; exit 1; }
grep -q '^FAIL bad(1): 2 checks failed$' u.out || { cat u.out; echo "failing case not named"; exit 1; }

printf 'echo no tmpfs here >&2\nexit 77\n' > t/tests/cli/g/gold-skip.sh
printf 'echo hello\n' > t/tests/cli/g/gold-ok.sh
echo hello > t/tests/cli/g/gold-ok.out
printf 'echo first\necho "no python3"\nexit 77\n' > t/tests/cli/g/script-skip.t
printf 'echo broken\nexit 1\n' > t/tests/cli/g/script-fail.t
GROUP= BIN=$PWD/t/bin sh t/tests/run "$PWD/t/u" > run.out 2>&1; st=$?
cat run.out
[ "$st" = 1 ] || { echo "runner exited $st, want 1"; exit 1; }
tail -n 1 run.out | grep -qx '2 passed, 3 failed, 2 skipped' || { echo "closing line"; exit 1; }
grep -qx 'checks: 3 passed, 3 failed (individual checks in the unit tests)' run.out || { echo "checks line"; exit 1; }
grep -qx 'skip g/gold-skip.sh: no tmpfs here' run.out || { echo "golden skip not named"; exit 1; }
grep -qx 'skip g/script-skip.t: no python3' run.out || { echo "script skip not named"; exit 1; }
grep -q '^FAIL g/gold-skip' run.out && { echo "a golden skip failed"; exit 1; }
grep -q '^FAIL g/script-fail.t' run.out || { echo "the failing script did not fail"; exit 1; }
# the skips are listed again just before the closing line
tail -n 4 run.out | head -n 3 | grep -qx '  g/gold-skip.sh: no tmpfs here' || { echo "no skip summary"; exit 1; }
exit 0
