/* FMI 2.0 Model Exchange cost through the C ABI: ns per fmi2GetDerivatives and per solver
 * call group fmi2SetContinuousStates + fmi2GetDerivatives + fmi2GetEventIndicators, at
 * points of an explicit Euler trajectory (states change between calls). Figures only.
 * usage: me_harness LIB GUID NX NZ N */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

typedef void *fmi2Component;
typedef int fmi2Status;
typedef struct {
    void *logger, *allocateMemory, *freeMemory, *stepFinished, *componentEnvironment;
} fmi2CallbackFunctions;
typedef struct {
    int newDiscreteStatesNeeded, terminateSimulation, nominalsOfContinuousStatesChanged,
        valuesOfContinuousStatesChanged, nextEventTimeDefined;
    double nextEventTime;
} fmi2EventInfo;

static double now(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

typedef fmi2Component (*InstantiateFn)(const char *, int, const char *, const char *, const fmi2CallbackFunctions *, int, int);
typedef fmi2Status (*SetupFn)(fmi2Component, int, double, double, int, double);
typedef fmi2Status (*CallFn)(fmi2Component);
typedef fmi2Status (*EventFn)(fmi2Component, fmi2EventInfo *);
typedef fmi2Status (*TimeFn)(fmi2Component, double);
typedef fmi2Status (*SetVecFn)(fmi2Component, const double *, size_t);
typedef fmi2Status (*GetVecFn)(fmi2Component, double *, size_t);
typedef void (*FreeFn)(fmi2Component);

#define LOAD(T, var, sym) T var; *(void **)(&var) = dlsym(lib, sym); if (!var) { fprintf(stderr, "missing %s\n", sym); return 2; }

int main(int argc, char **argv) {
    if (argc < 6) { fprintf(stderr, "usage: %s LIB GUID NX NZ N\n", argv[0]); return 2; }
    void *lib = dlopen(argv[1], RTLD_NOW);
    if (!lib) { fprintf(stderr, "%s\n", dlerror()); return 2; }
    size_t nx = (size_t)atol(argv[3]), nz = (size_t)atol(argv[4]);
    long n = atol(argv[5]);
    LOAD(InstantiateFn, inst, "fmi2Instantiate");
    LOAD(SetupFn, setup, "fmi2SetupExperiment");
    LOAD(CallFn, enter, "fmi2EnterInitializationMode");
    LOAD(CallFn, exitinit, "fmi2ExitInitializationMode");
    LOAD(EventFn, nds, "fmi2NewDiscreteStates");
    LOAD(CallFn, ectm, "fmi2EnterContinuousTimeMode");
    LOAD(TimeFn, settime, "fmi2SetTime");
    LOAD(SetVecFn, setx, "fmi2SetContinuousStates");
    LOAD(GetVecFn, getx, "fmi2GetContinuousStates");
    LOAD(GetVecFn, getdx, "fmi2GetDerivatives");
    LOAD(GetVecFn, getz, "fmi2GetEventIndicators");
    LOAD(FreeFn, freeinst, "fmi2FreeInstance");
    fmi2CallbackFunctions cb = {0};
    fmi2Component c = inst("bench", 0, argv[2], NULL, &cb, 0, 0);
    if (!c) { fprintf(stderr, "instantiate failed\n"); return 3; }
    fmi2EventInfo info;
    if (setup(c, 0, 0, 0, 0, 0) || enter(c) || exitinit(c) > 1 || nds(c, &info) > 1 || ectm(c)) {
        fprintf(stderr, "init failed\n");
        return 4;
    }
    double *x = calloc(nx, sizeof *x), *x0 = calloc(nx, sizeof *x0), *dx = calloc(nx, sizeof *dx);
    double *z = calloc(nz, sizeof *z);
    getx(c, x0, nx);
    double h = 1e-7, sink = 0;
    double best_d = 1e300, best_g = 1e300;
    for (int run = 0; run < 5; run++) {
        /* GetDerivatives alone (the states set once) */
        for (size_t i = 0; i < nx; i++) x[i] = x0[i];
        setx(c, x, nx);
        double t0 = now();
        for (long k = 0; k < n; k++) {
            if (getdx(c, dx, nx)) { fprintf(stderr, "GetDerivatives failed\n"); return 5; }
            sink += dx[k % nx];
        }
        double d = (now() - t0) / n * 1e9;
        /* the solver's group along an Euler trajectory */
        t0 = now();
        double t = 0;
        for (long k = 0; k < n; k++) {
            for (size_t i = 0; i < nx; i++) x[i] += h * dx[i];
            t += h;
            settime(c, t);
            if (setx(c, x, nx) || getdx(c, dx, nx) || getz(c, z, nz)) { fprintf(stderr, "group failed at %ld\n", k); return 6; }
            sink += z[0];
        }
        double g = (now() - t0) / n * 1e9;
        if (d < best_d) best_d = d;
        if (g < best_g) best_g = g;
    }
    printf("%.1f %.1f\n", best_d, best_g);
    fprintf(stderr, "(checksum %g)\n", sink);
    freeinst(c);
    return 0;
}
