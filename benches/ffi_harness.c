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

#include "../tests/common/fmi2_host.h"

static void logger(void *env, const char *name, fmi2Status s, const char *cat, const char *msg, ...) {
  (void)env;
  fprintf(stderr, "[%s][%d][%s] %s\n", name, s, cat, msg);
}

static void *lookup(void *lib, const char *name) { return dlsym(lib, name); }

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
  Fmi2Functions F;
  if (fmi2_host_load(&F, lookup, lib, stderr)) return 2;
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
    fmi2Component c = F.Instantiate("bench", 1, argv[2], "", &cb, 0, 0);
    if (!c) return 3;
    if (true_vr >= 0) {
      unsigned bvr = (unsigned)true_vr;
      int one = 1;
      if (F.SetBoolean(c, &bvr, 1, &one)) return 4;
    }
    if (F.SetupExperiment(c, 0, 0, 0.0, 0, 0) || F.EnterInitializationMode(c) || F.ExitInitializationMode(c)) return 4;
    double t0 = now();
    for (long k = 0; k < n; k++) {
      if (F.DoStep(c, k * h, h, 1) > 1) { fprintf(stderr, "doStep failed at %ld\n", k); return 5; }
      F.GetReal(c, vr, nvr, val);
      sink += val[0];
    }
    runs[r] = (now() - t0) * 1e9 / n;
    F.FreeInstance(c);
  }
  qsort(runs, 5, sizeof runs[0], cmp);
  printf("ns_per_step %.1f\n", runs[2]);
  fprintf(stderr, "(checksum %g)\n", sink);
  free(vr);
  free(val);
  return 0;
}
