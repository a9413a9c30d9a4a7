/* Native FMI 2.0 CS harness: dlopens an FMU's binary and times fmi2DoStep + fmi2GetReal of
 * all outputs through the C ABI.
 *   ffi_harness LIB.so GUID STEP NSTEPS TRUE_VR VR [VR ...]
 * TRUE_VR: a Boolean parameter set to true before initialization (-1: none).
 * Prints "ns_per_step <value>" (median of 5 runs). Built and run by scripts/bench-ffi.sh. */
#define _POSIX_C_SOURCE 199309L
#include <dlfcn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

typedef void *fmi2Component;
typedef int fmi2Status;
typedef struct {
  void (*logger)(void *, const char *, fmi2Status, const char *, const char *, ...);
  void *(*allocateMemory)(size_t, size_t);
  void (*freeMemory)(void *);
  void (*stepFinished)(void *, fmi2Status);
  void *componentEnvironment;
} fmi2CallbackFunctions;

static void logger(void *env, const char *name, fmi2Status s, const char *cat, const char *msg, ...) {
  (void)env;
  fprintf(stderr, "[%s][%d][%s] %s\n", name, s, cat, msg);
}

typedef fmi2Component (*Instantiate)(const char *, int, const char *, const char *,
                                     const fmi2CallbackFunctions *, int, int);
typedef fmi2Status (*SetupExperiment)(fmi2Component, int, double, double, int, double);
typedef fmi2Status (*Mode)(fmi2Component);
typedef fmi2Status (*DoStep)(fmi2Component, double, double, int);
typedef fmi2Status (*GetReal)(fmi2Component, const unsigned *, size_t, double *);
typedef fmi2Status (*SetBoolean)(fmi2Component, const unsigned *, size_t, const int *);
typedef void (*FreeInstance)(fmi2Component);

#define LOAD(T, var, sym) T var = (T)dlsym(lib, sym); if (!var) { fprintf(stderr, "missing %s\n", sym); return 2; }

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static int cmp(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

int main(int argc, char **argv) {
  if (argc < 7) { fprintf(stderr, "usage: %s LIB GUID STEP NSTEPS TRUE_VR VR...\n", argv[0]); return 2; }
  void *lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
  if (!lib) { fprintf(stderr, "%s\n", dlerror()); return 2; }
  LOAD(Instantiate, fmi2Instantiate, "fmi2Instantiate")
  LOAD(SetupExperiment, fmi2SetupExperiment, "fmi2SetupExperiment")
  LOAD(Mode, fmi2EnterInitializationMode, "fmi2EnterInitializationMode")
  LOAD(Mode, fmi2ExitInitializationMode, "fmi2ExitInitializationMode")
  LOAD(DoStep, fmi2DoStep, "fmi2DoStep")
  LOAD(GetReal, fmi2GetReal, "fmi2GetReal")
  LOAD(FreeInstance, fmi2FreeInstance, "fmi2FreeInstance")
  LOAD(SetBoolean, fmi2SetBoolean, "fmi2SetBoolean")
  double h = atof(argv[3]);
  long n = atol(argv[4]);
  long true_vr = atol(argv[5]);
  size_t nvr = (size_t)(argc - 6);
  unsigned *vr = malloc(nvr * sizeof *vr);
  double *val = malloc(nvr * sizeof *val);
  for (size_t i = 0; i < nvr; i++) vr[i] = (unsigned)atol(argv[6 + i]);
  fmi2CallbackFunctions cb = {logger, calloc, free, NULL, NULL};
  double runs[5];
  double sink = 0;
  for (int r = 0; r < 5; r++) {
    fmi2Component c = fmi2Instantiate("bench", 1, argv[2], "", &cb, 0, 0);
    if (!c) return 3;
    if (true_vr >= 0) {
      unsigned bvr = (unsigned)true_vr;
      int one = 1;
      if (fmi2SetBoolean(c, &bvr, 1, &one)) return 4;
    }
    if (fmi2SetupExperiment(c, 0, 0, 0.0, 0, 0) || fmi2EnterInitializationMode(c) || fmi2ExitInitializationMode(c)) return 4;
    double t0 = now();
    for (long k = 0; k < n; k++) {
      if (fmi2DoStep(c, k * h, h, 1) > 1) { fprintf(stderr, "doStep failed at %ld\n", k); return 5; }
      fmi2GetReal(c, vr, nvr, val);
      sink += val[0];
    }
    runs[r] = (now() - t0) * 1e9 / n;
    fmi2FreeInstance(c);
  }
  qsort(runs, 5, sizeof runs[0], cmp);
  printf("ns_per_step %.1f\n", runs[2]);
  fprintf(stderr, "(checksum %g)\n", sink);
  free(vr);
  free(val);
  return 0;
}
