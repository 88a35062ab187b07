/* The C half of the CasADi peer benchmark (run.py, see generated-demo/README.md): times CasADi's generated
 * fk / jacobian / mass_matrix / inverse_dynamics, called through CasADi's own C API as its users call them, on
 * run.py's precomputed inputs, and writes their outputs for the check. Linked with one variant of the generated
 * code (libm's sin and cos, or kingen's sincos); compiled separately from it, as a user would.
 *
 *   harness time <inputs.bin> <repetitions>          one line per kernel and repetition: "<kernel> <ns per call>"
 *   harness check <inputs.bin> <count> <out.bin>     outputs of the first <count> samples, then the sincos check
 *
 * inputs.bin: n samples as three little-endian double arrays q[n][6], qd[n][6], qdd[n][6]. out.bin: per sample
 * fk (16, row-major), jacobian (36, row-major), mass_matrix (36, row-major), inverse_dynamics (6). CasADi's
 * matrices are column-major; the check transposes them. */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "casadi_puma.h"

/* The variant's sine and cosine (defined in the generated file's prelude by run.py). */
void peer_sincos(double x, double* s, double* c);
const char* peer_trig_name(void);

typedef int (*kernel_fn)(const casadi_real**, casadi_real**, casadi_int*, casadi_real*, int);
typedef int (*work_fn)(casadi_int*, casadi_int*, casadi_int*, casadi_int*);

typedef struct {
    const char* name;
    kernel_fn f;
    work_fn work;
    int inputs;
    casadi_int* iw;
    casadi_real* w;
} kernel;

static kernel kernels[4] = {
    {"fk", fk, fk_work, 1, 0, 0},
    {"jacobian", jacobian, jacobian_work, 1, 0, 0},
    {"mass_matrix", mass_matrix, mass_matrix_work, 1, 0, 0},
    {"inverse_dynamics", inverse_dynamics, inverse_dynamics_work, 3, 0, 0},
};

static size_t n;
static double *q, *qd, *qdd;

static void read_inputs(const char* path) {
    FILE* f = fopen(path, "rb");
    if (!f) { perror(path); exit(1); }
    fseek(f, 0, SEEK_END);
    long bytes = ftell(f);
    fseek(f, 0, SEEK_SET);
    if (bytes <= 0 || bytes % (3 * 6 * 8) != 0) { fprintf(stderr, "%s: not three arrays of double[6]\n", path); exit(1); }
    n = (size_t)bytes / (3 * 6 * 8);
    double* all = malloc((size_t)bytes);
    if (!all || fread(all, 1, (size_t)bytes, f) != (size_t)bytes) { fprintf(stderr, "%s: short read\n", path); exit(1); }
    fclose(f);
    q = all;
    qd = all + 6 * n;
    qdd = all + 12 * n;
}

static void setup(void) {
    for (int k = 0; k < 4; k++) {
        casadi_int sz_arg, sz_res, sz_iw, sz_w;
        kernels[k].work(&sz_arg, &sz_res, &sz_iw, &sz_w);
        if (sz_arg > 3 || sz_res > 1) { fprintf(stderr, "%s: unexpected work sizes\n", kernels[k].name); exit(1); }
        kernels[k].iw = calloc((size_t)sz_iw + 1, sizeof(casadi_int));
        kernels[k].w = calloc((size_t)sz_w + 1, sizeof(casadi_real));
    }
}

static inline void call(const kernel* k, size_t i, double* out) {
    const casadi_real* arg[3] = {q + 6 * i, qd + 6 * i, qdd + 6 * i};
    casadi_real* res[1] = {out};
    k->f(arg, res, k->iw, k->w, 0);
}

static double now(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec * 1e9 + (double)t.tv_nsec;
}

/* One timing loop per kernel, each calling its CasADi function directly (not through the table's pointer). */
#define TIME_LOOP(F, K)                                                               \
    do {                                                                              \
        const double start = now();                                                   \
        for (size_t i = 0; i < n; i++) {                                              \
            const casadi_real* arg[3] = {q + 6 * i, qd + 6 * i, qdd + 6 * i};         \
            casadi_real* res[1] = {out};                                              \
            F(arg, res, kernels[K].iw, kernels[K].w, 0);                              \
        }                                                                             \
        const double ns = (now() - start) / (double)n;                                \
        sink += out[0];                                                               \
        printf("%s %.3f\n", kernels[K].name, ns);                                    \
    } while (0)

static void time_kernels(int repetitions) {
    static double out[36];
    double sink = 0;
    for (int r = 0; r < repetitions; r++) {
        TIME_LOOP(fk, 0);
        TIME_LOOP(jacobian, 1);
        TIME_LOOP(mass_matrix, 2);
        TIME_LOOP(inverse_dynamics, 3);
    }
    fprintf(stderr, "checksum %g\n", sink);
}

static void check(size_t count, const char* path) {
    if (count > n) count = n;
    FILE* f = fopen(path, "wb");
    if (!f) { perror(path); exit(1); }
    for (size_t i = 0; i < count; i++) {
        double out[36], row[94];
        size_t at = 0;
        call(&kernels[0], i, out);
        for (int r = 0; r < 4; r++) for (int c = 0; c < 4; c++) row[at++] = out[c * 4 + r];
        call(&kernels[1], i, out);
        for (int r = 0; r < 6; r++) for (int c = 0; c < 6; c++) row[at++] = out[c * 6 + r];
        call(&kernels[2], i, out);
        for (int r = 0; r < 6; r++) for (int c = 0; c < 6; c++) row[at++] = out[c * 6 + r];
        call(&kernels[3], i, out);
        for (int r = 0; r < 6; r++) row[at++] = out[r];
        fwrite(row, sizeof(double), 94, f);
    }
    fclose(f);
    /* the variant's sine and cosine against libm's on every joint angle of the inputs */
    double worst = 0, worst_ulp = 0;
    for (size_t i = 0; i < 6 * n; i++) {
        double s, c;
        peer_sincos(q[i], &s, &c);
        const double es = fabs(s - sin(q[i])), ec = fabs(c - cos(q[i]));
        const double us = es / (nextafter(fabs(sin(q[i])), INFINITY) - fabs(sin(q[i])));
        const double uc = ec / (nextafter(fabs(cos(q[i])), INFINITY) - fabs(cos(q[i])));
        if (es > worst) worst = es;
        if (ec > worst) worst = ec;
        if (us > worst_ulp) worst_ulp = us;
        if (uc > worst_ulp) worst_ulp = uc;
    }
    printf("sincos %s %zu %.3e %.2f\n", peer_trig_name(), 6 * n, worst, worst_ulp);
}

int main(int argc, char** argv) {
    if (argc == 4 && !strcmp(argv[1], "time")) {
        read_inputs(argv[2]);
        setup();
        time_kernels(atoi(argv[3]));
    } else if (argc == 5 && !strcmp(argv[1], "check")) {
        read_inputs(argv[2]);
        setup();
        check((size_t)atoll(argv[3]), argv[4]);
    } else {
        fprintf(stderr, "usage: harness time <inputs.bin> <repetitions> | check <inputs.bin> <count> <out.bin>\n");
        return 2;
    }
    return 0;
}
