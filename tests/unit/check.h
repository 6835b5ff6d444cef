/* check.h - the unit-test harness: CHECK and CHECK_NEAR report file:line and
 * count; RUN(test_function(...)) runs one test case, which passes when none
 * of its checks fails; check_done() prints the checks on a line of their own
 * ("checks: N passed, N failed"), then the cases ("N passed, N failed"), and
 * returns the status.  A failed check outside RUN counts as one failed case.
 * Include in exactly one translation unit per test binary. */
#ifndef SEAT_CHECK_H
#define SEAT_CHECK_H

#include <math.h>
#include <stdio.h>

static int check_passed_, check_failed_;
static int check_cases_passed_, check_cases_failed_, check_failed_in_cases_;

static inline void check_(int ok, const char *expr, const char *file, int line)
{
    if (ok) {
        check_passed_++;
        return;
    }
    check_failed_++;
    printf("%s:%d: check failed: %s\n", file, line, expr);
}

/* |got - want| <= abs_tol + rel_tol * |want|; NaN never passes. */
static inline void check_near_(double got, double want, double rel_tol,
                        double abs_tol, const char *expr, const char *file,
                        int line)
{
    double tol = abs_tol + rel_tol * fabs(want);
    if (fabs(got - want) <= tol) {
        check_passed_++;
        return;
    }
    check_failed_++;
    printf("%s:%d: %s = %.17g, want %.17g (tolerance %.3g)\n", file, line,
           expr, got, want, tol);
}

#define CHECK(cond) check_((cond) ? 1 : 0, #cond, __FILE__, __LINE__)
#define CHECK_NEAR(got, want, rel_tol, abs_tol)                             \
    check_near_((got), (want), (rel_tol), (abs_tol), #got, __FILE__,        \
                __LINE__)

/* Count the case run by RUN, named name, that began when check_failed_
 * was failed_before. */
static inline void check_case_(const char *name, int failed_before)
{
    int failed = check_failed_ - failed_before;
    check_failed_in_cases_ += failed;
    if (failed == 0) {
        check_cases_passed_++;
        return;
    }
    check_cases_failed_++;
    printf("FAIL %s: %d check%s failed\n", name, failed, failed == 1 ? "" : "s");
}

#define RUN(call)                                                          \
    do {                                                                   \
        int check_before_ = check_failed_;                                 \
        call;                                                              \
        check_case_(#call, check_before_);                                 \
    } while (0)

static inline int check_done(void)
{
    if (check_failed_ > check_failed_in_cases_)
        check_cases_failed_++; /* checks outside any RUN, e.g. in main */
    printf("checks: %d passed, %d failed\n", check_passed_, check_failed_);
    printf("%d passed, %d failed\n", check_cases_passed_,
           check_cases_failed_);
    return check_failed_ ? 1 : 0;
}

#endif
