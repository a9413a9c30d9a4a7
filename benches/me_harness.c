/* FMI 2.0 Model Exchange cost through the C ABI: ns per fmi2GetDerivatives, per solver
 * call group fmi2SetContinuousStates + fmi2GetDerivatives + fmi2GetEventIndicators, at
 * points of an explicit Euler trajectory (states change between calls), and per Jacobian
 * column (fmi2GetDirectionalDerivative of every state derivative along the first state,
 * value references STATE_VR and DER_VR0 + k, as build-fmu numbers them). Figures only.
 * usage: me_harness LIB GUID NX NZ N STATE_VR DER_VR0 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "../tests/common/fmi2_host.h"

static double now(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static void *lookup(void *lib, const char *name) { return dlsym(lib, name); }

int main(int argc, char **argv) {
    if (argc < 8) { fprintf(stderr, "usage: %s LIB GUID NX NZ N STATE_VR DER_VR0\n", argv[0]); return 2; }
    void *lib = dlopen(argv[1], RTLD_NOW);
    if (!lib) { fprintf(stderr, "%s\n", dlerror()); return 2; }
    size_t nx = (size_t)atol(argv[3]), nz = (size_t)atol(argv[4]);
    long n = atol(argv[5]);
    Fmi2Functions F;
    if (fmi2_host_load(&F, lookup, lib, stderr)) return 2;
    fmi2CallbackFunctions cb = {0};
    fmi2Component c = F.Instantiate("bench", 0, argv[2], NULL, &cb, 0, 0);
    if (!c) { fprintf(stderr, "instantiate failed\n"); return 3; }
    fmi2EventInfo info;
    if (F.SetupExperiment(c, 0, 0, 0, 0, 0) || F.EnterInitializationMode(c) || F.ExitInitializationMode(c) > 1 || F.NewDiscreteStates(c, &info) > 1 || F.EnterContinuousTimeMode(c)) {
        fprintf(stderr, "init failed\n");
        return 4;
    }
    double *x = calloc(nx, sizeof *x), *x0 = calloc(nx, sizeof *x0), *dx = calloc(nx, sizeof *dx);
    double *z = calloc(nz, sizeof *z);
    F.GetContinuousStates(c, x0, nx);
    double h = 1e-7, sink = 0;
    double best_d = 1e300, best_g = 1e300, best_j = 1e300;
    fmi2ValueReference known = (fmi2ValueReference)atol(argv[6]);
    fmi2ValueReference *unknown = calloc(nx, sizeof *unknown);
    for (size_t i = 0; i < nx; i++) unknown[i] = (fmi2ValueReference)(atol(argv[7]) + (long)i);
    double *col = calloc(nx, sizeof *col), seed = 1.0;
    for (int run = 0; run < 5; run++) {
        /* GetDerivatives alone (the states set once) */
        for (size_t i = 0; i < nx; i++) x[i] = x0[i];
        F.SetContinuousStates(c, x, nx);
        double t0 = now();
        for (long k = 0; k < n; k++) {
            if (F.GetDerivatives(c, dx, nx)) { fprintf(stderr, "GetDerivatives failed\n"); return 5; }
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
            if (F.SetContinuousStates(c, x, nx) || F.GetDerivatives(c, dx, nx) || F.GetEventIndicators(c, z, nz)) { fprintf(stderr, "group failed at %ld\n", k); return 6; }
            sink += z[0];
        }
        double g = (now() - t0) / n * 1e9;
        /* one Jacobian column (a tenth of the calls: it is the costlier one) */
        long nj = n / 10 > 0 ? n / 10 : 1;
        t0 = now();
        for (long k = 0; k < nj; k++) {
            if (F.GetDirectionalDerivative(c, unknown, nx, &known, 1, &seed, col)) { fprintf(stderr, "GetDirectionalDerivative failed\n"); return 7; }
            sink += col[k % nx];
        }
        double j = (now() - t0) / nj * 1e9;
        if (d < best_d) best_d = d;
        if (g < best_g) best_g = g;
        if (j < best_j) best_j = j;
    }
    printf("%.1f %.1f %.1f\n", best_d, best_g, best_j);
    fprintf(stderr, "(checksum %g)\n", sink);
    F.FreeInstance(c);
    return 0;
}
