/* Native FMI 3.0 CS harness, the twin of ffi_harness.c: dlopens an FMU's binary and times
 * fmi3DoStep + fmi3GetFloat64 of all outputs through the C ABI.
 *   ffi3_harness LIB.so TOKEN STEP NSTEPS TRUE_VR VR [VR ...]
 * TRUE_VR: a Boolean parameter set to true before initialization (-1: none).
 * Prints "ns_per_step <value>" (median of 5 runs). Built and run by scripts/bench-ffi.sh. */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "fmi3_bench.h"

static void logger(fmi3InstanceEnvironment env, fmi3Status s, fmi3String cat, fmi3String msg) {
  (void)env;
  fprintf(stderr, "[%d][%s] %s\n", s, cat, msg);
}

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
  if (argc < 7) { fprintf(stderr, "usage: %s LIB TOKEN STEP NSTEPS TRUE_VR VR...\n", argv[0]); return 2; }
  void *lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
  if (!lib) { fprintf(stderr, "%s\n", dlerror()); return 2; }
  Fmi3Functions F;
  if (fmi3_bench_load(&F, lib)) return 2;
  double h = atof(argv[3]);
  long n = atol(argv[4]);
  long true_vr = atol(argv[5]);
  size_t nvr = (size_t)(argc - 6);
  fmi3ValueReference *vr = malloc(nvr * sizeof *vr);
  double *val = malloc(nvr * sizeof *val);
  for (size_t i = 0; i < nvr; i++) vr[i] = (fmi3ValueReference)atol(argv[6 + i]);
  double runs[5];
  double sink = 0;
  for (int r = 0; r < 5; r++) {
    /* no Event Mode, no early return: a step is the whole communication step, as in 2.0 */
    fmi3Instance c = F.InstantiateCoSimulation("bench", argv[2], NULL, false, false, false, false,
                                               NULL, 0, NULL, logger, NULL);
    if (!c) return 3;
    if (true_vr >= 0) {
      fmi3ValueReference bvr = (fmi3ValueReference)true_vr;
      fmi3Boolean one = true;
      if (F.SetBoolean(c, &bvr, 1, &one, 1)) return 4;
    }
    if (F.EnterInitializationMode(c, false, 0, 0.0, false, 0) || F.ExitInitializationMode(c)) return 4;
    fmi3Boolean event, term, early;
    double last;
    double t0 = now();
    for (long k = 0; k < n; k++) {
      if (F.DoStep(c, k * h, h, true, &event, &term, &early, &last) > fmi3Warning || term) {
        fprintf(stderr, "doStep failed at %ld\n", k);
        return 5;
      }
      F.GetFloat64(c, vr, nvr, val, nvr);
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
