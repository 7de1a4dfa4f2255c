#ifndef TEDDYX_TEST_RANDOM_H
#define TEDDYX_TEST_RANDOM_H

/* A small deterministic generator (xorshift64*) so the random C tests repeat exactly. */
static inline double test_random(unsigned long long *state) {
    unsigned long long x = *state;
    x ^= x >> 12;
    x ^= x << 25;
    x ^= x >> 27;
    *state = x;
    return (double)((x * 2685821657736338717ULL) >> 11) / 9007199254740992.0;
}

#endif
