#ifndef TEDDYX_CHECK_H
#define TEDDYX_CHECK_H

#include <math.h>
#include <stdio.h>
#include <time.h>

/* The C tests' one assertion: reports file, line and the failed condition, and counts it. */
static int failures = 0;
#define CHECK(cond)                                                                  \
    do {                                                                             \
        if (!(cond)) {                                                               \
            fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #cond); \
            failures++;                                                              \
        }                                                                            \
    } while (0)
#define CHECK_NEAR(a, b, tolerance)                                                                       \
    do {                                                                                                  \
        double check_a_ = (a), check_b_ = (b);                                                            \
        if (!(fabs(check_a_ - check_b_) <= (tolerance))) {                                                \
            fprintf(stderr, "%s:%d: CHECK_NEAR failed: %s = %.9g, %s = %.9g\n", __FILE__, __LINE__, #a, check_a_, \
                    #b, check_b_);                                                                        \
            failures++;                                                                                   \
        }                                                                                                 \
    } while (0)

static inline void sleep_ms(int ms) {
    struct timespec t = {ms / 1000, (long)(ms % 1000) * 1000000L};
    nanosleep(&t, NULL);
}

/* Polls until cond holds or ms pass: what another thread does, waited for with a deadline instead
 * of a fixed sleep a loaded machine can outlast. */
#define WAIT_FOR(cond, ms)                                                          \
    do {                                                                            \
        for (int waited_ = 0; !(cond) && waited_ < (ms); waited_ += 5) sleep_ms(5); \
    } while (0)

/* How long AWAIT waits: only a loop that stopped takes this long. */
#define AWAIT_MS 60000

/* Waits up to AWAIT_MS for cond, then checks it. */
#define AWAIT(cond)              \
    do {                         \
        WAIT_FOR(cond, AWAIT_MS); \
        CHECK(cond);             \
    } while (0)

static int finish(const char *name) {
    if (failures == 0) printf("%s: all checks passed\n", name);
    return failures == 0 ? 0 : 1;
}

#endif
