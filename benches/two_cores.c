/* The machine's own two-core scaling, the references of benches/two_cores.py: how much faster two threads
 * do the same work than one, for work in registers only and for work through memory.
 *
 *   two_cores fma    ROUNDS   eight independent chains of AVX2 fused multiply-adds per thread, no memory
 *   two_cores stream ROUNDS   a streaming copy (128 MiB in, 128 MiB out per thread, non-temporal stores)
 *
 * Each round times one thread doing the work, then two threads each doing the same work at once, and prints
 * the scaling 2 * one / two (2.00 when the second processor adds all of its speed). Built by two_cores.py with
 * `gcc -O2 -mavx2 -mfma -pthread`. */
#include <immintrin.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define FMA_STEPS 50000000L
#define STREAM_DOUBLES (16L << 20)

/* Written at the end of each thread's work, so that the compiler keeps the work. */
volatile double sink[2];
static double *source[2], *target[2];

static double now(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + t.tv_nsec * 1e-9;
}

static void *fma_work(void *arg) {
    long id = (long)arg;
    __m256d x[8];
    for (int k = 0; k < 8; k++) x[k] = _mm256_set1_pd(1.0 + 1e-9 * (id + k));
    const __m256d m = _mm256_set1_pd(0.9999999), c = _mm256_set1_pd(1e-7);
    for (long i = 0; i < FMA_STEPS; i++)
        for (int k = 0; k < 8; k++) x[k] = _mm256_fmadd_pd(x[k], m, c);
    __m256d s = x[0];
    for (int k = 1; k < 8; k++) s = _mm256_add_pd(s, x[k]);
    double out[4];
    _mm256_storeu_pd(out, s);
    sink[id] = out[0];
    return NULL;
}

static void *stream_work(void *arg) {
    long id = (long)arg;
    const double *s = source[id];
    double *d = target[id];
    for (long i = 0; i < STREAM_DOUBLES; i += 4) {
        __m256d x = _mm256_load_pd(s + i);
        _mm256_stream_pd(d + i, _mm256_add_pd(x, x));
    }
    _mm_sfence();
    sink[id] = d[id];
    return NULL;
}

int main(int argc, char **argv) {
    if (argc != 3 || (strcmp(argv[1], "fma") != 0 && strcmp(argv[1], "stream") != 0)) {
        fprintf(stderr, "usage: two_cores fma|stream ROUNDS\n");
        return 2;
    }
    void *(*work)(void *) = strcmp(argv[1], "fma") == 0 ? fma_work : stream_work;
    int rounds = atoi(argv[2]);
    if (work == stream_work)
        for (int k = 0; k < 2; k++) {
            source[k] = aligned_alloc(64, STREAM_DOUBLES * sizeof(double));
            target[k] = aligned_alloc(64, STREAM_DOUBLES * sizeof(double));
            if (!source[k] || !target[k]) return 1;
            /* Mapped before the clock starts. */
            memset(source[k], 0, STREAM_DOUBLES * sizeof(double));
            memset(target[k], 0, STREAM_DOUBLES * sizeof(double));
        }
    for (int r = 0; r < rounds; r++) {
        double t0 = now();
        work((void *)0);
        double one = now() - t0;
        pthread_t a, b;
        t0 = now();
        pthread_create(&a, NULL, work, (void *)0);
        pthread_create(&b, NULL, work, (void *)1);
        pthread_join(a, NULL);
        pthread_join(b, NULL);
        double two = now() - t0;
        printf("%.3f\n", 2.0 * one / two);
    }
    return 0;
}
