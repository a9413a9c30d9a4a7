/* FMI 2.0 Model Exchange cost through the C ABI: ns per fmi2GetDerivatives and per solver
 * call group fmi2SetContinuousStates + fmi2GetDerivatives + fmi2GetEventIndicators, at
 * points of an explicit Euler trajectory (states change between calls). Figures only.
 * usage: me_harness LIB GUID NX NZ N */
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
    if (argc < 6) { fprintf(stderr, "usage: %s LIB GUID NX NZ N\n", argv[0]); return 2; }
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
    double best_d = 1e300, best_g = 1e300;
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
        if (d < best_d) best_d = d;
        if (g < best_g) best_g = g;
    }
    printf("%.1f %.1f\n", best_d, best_g);
    fprintf(stderr, "(checksum %g)\n", sink);
    F.FreeInstance(c);
    return 0;
}
