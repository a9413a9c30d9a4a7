/* FMI 3.0 Model Exchange cost through the C ABI, the twin of me_harness.c: ns per
 * fmi3GetContinuousStateDerivatives, per solver call group fmi3SetTime +
 * fmi3SetContinuousStates + fmi3GetContinuousStateDerivatives + fmi3GetEventIndicators, at
 * points of an explicit Euler trajectory (states change between calls), and per Jacobian
 * column (fmi3GetDirectionalDerivative of the state derivatives UNKNOWN_VR... along the
 * state KNOWN_VR, NSENS values in all; KNOWN_VR = -1: no column, "-"). The numbers of
 * states and event indicators are the instance's (fmi3GetNumberOfContinuousStates,
 * fmi3GetNumberOfEventIndicators), not the XML's. Figures only.
 * usage: me3_harness LIB TOKEN N KNOWN_VR NSENS [UNKNOWN_VR ...]
 * Prints "NX NZ DERIVATIVES GROUP COLUMN" (ns, best of 5 runs). */
#define _GNU_SOURCE
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "fmi3_bench.h"

static double now(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

int main(int argc, char **argv) {
    if (argc < 6) { fprintf(stderr, "usage: %s LIB TOKEN N KNOWN_VR NSENS [UNKNOWN_VR ...]\n", argv[0]); return 2; }
    void *lib = dlopen(argv[1], RTLD_NOW);
    if (!lib) { fprintf(stderr, "%s\n", dlerror()); return 2; }
    long n = atol(argv[3]);
    long known_vr = atol(argv[4]);
    size_t nsens = (size_t)atol(argv[5]), nu = (size_t)(argc - 6);
    Fmi3Functions F;
    if (fmi3_bench_load(&F, lib)) return 2;
    fmi3Instance c = F.InstantiateModelExchange("bench", argv[2], NULL, false, false, NULL, NULL);
    if (!c) { fprintf(stderr, "instantiate failed\n"); return 3; }
    fmi3Boolean need, term, nominals, values, defined;
    double next;
    if (F.EnterInitializationMode(c, false, 0, 0, false, 0) || F.ExitInitializationMode(c) > fmi3Warning ||
        F.UpdateDiscreteStates(c, &need, &term, &nominals, &values, &defined, &next) > fmi3Warning) {
        fprintf(stderr, "init failed\n");
        return 4;
    }
    /* the sizes in Event Mode: 3.0.2 lists fmi3GetNumberOfContinuousStates and
     * fmi3GetNumberOfEventIndicators in Instantiated and Event Mode only */
    size_t nx = 0, nz = 0;
    if (F.GetNumberOfContinuousStates(c, &nx) || F.GetNumberOfEventIndicators(c, &nz) || nx == 0 ||
        F.EnterContinuousTimeMode(c)) {
        fprintf(stderr, "sizes failed\n");
        return 4;
    }
    double *x = calloc(nx, sizeof *x), *x0 = calloc(nx, sizeof *x0), *dx = calloc(nx, sizeof *dx);
    double *z = calloc(nz ? nz : 1, sizeof *z);
    F.GetContinuousStates(c, x0, nx);
    double h = 1e-7, sink = 0;
    double best_d = 1e300, best_g = 1e300, best_j = 1e300;
    fmi3ValueReference known = (fmi3ValueReference)known_vr;
    fmi3ValueReference *unknown = calloc(nu ? nu : 1, sizeof *unknown);
    for (size_t i = 0; i < nu; i++) unknown[i] = (fmi3ValueReference)atol(argv[6 + i]);
    double *col = calloc(nsens ? nsens : 1, sizeof *col), seed = 1.0;
    for (int run = 0; run < 5; run++) {
        /* GetContinuousStateDerivatives alone (the states set once) */
        for (size_t i = 0; i < nx; i++) x[i] = x0[i];
        F.SetContinuousStates(c, x, nx);
        double t0 = now();
        for (long k = 0; k < n; k++) {
            if (F.GetContinuousStateDerivatives(c, dx, nx)) { fprintf(stderr, "GetContinuousStateDerivatives failed\n"); return 5; }
            sink += dx[k % nx];
        }
        double d = (now() - t0) / n * 1e9;
        /* the solver's group along an Euler trajectory */
        t0 = now();
        double t = 0;
        for (long k = 0; k < n; k++) {
            for (size_t i = 0; i < nx; i++) x[i] += h * dx[i];
            t += h;
            F.SetTime(c, t);
            if (F.SetContinuousStates(c, x, nx) || F.GetContinuousStateDerivatives(c, dx, nx) || F.GetEventIndicators(c, z, nz)) { fprintf(stderr, "group failed at %ld\n", k); return 6; }
            sink += nz ? z[0] : 0;
        }
        double g = (now() - t0) / n * 1e9;
        /* one Jacobian column (a tenth of the calls: it is the costlier one) */
        if (known_vr >= 0 && nu > 0) {
            long nj = n / 10 > 0 ? n / 10 : 1;
            t0 = now();
            for (long k = 0; k < nj; k++) {
                if (F.GetDirectionalDerivative(c, unknown, nu, &known, 1, &seed, 1, col, nsens)) { fprintf(stderr, "GetDirectionalDerivative failed\n"); return 7; }
                sink += col[(size_t)k % nsens];
            }
            double j = (now() - t0) / nj * 1e9;
            if (j < best_j) best_j = j;
        }
        if (d < best_d) best_d = d;
        if (g < best_g) best_g = g;
    }
    if (known_vr >= 0 && nu > 0)
        printf("%zu %zu %.1f %.1f %.1f\n", nx, nz, best_d, best_g, best_j);
    else
        printf("%zu %zu %.1f %.1f -\n", nx, nz, best_d, best_g);
    fprintf(stderr, "(checksum %g)\n", sink);
    F.Terminate(c);
    F.FreeInstance(c);
    return 0;
}
