/* The results of one FMU's default experiment through the C ABI, exactly: dlopens the FMU's
 * binary, runs FMI 2.0 or FMI 3.0 Co-Simulation from START to STOP in communication steps
 * of STEP (the point of step k is START + k STEP) and prints
 *   - every EVERY steps (and at STOP) one line "t v1 v2 ..." of the Float64/Real outputs
 *     VR... (NVALUES values in all: an FMI 3.0 array counts its elements), as C99 hex
 *     floats (%a: every bit);
 *   - where a step ends the run with Discard (a model stop, e.g. the controller alone
 *     crossing a barrier: fmi2Terminated / terminateSimulation), "stopped <t> <status>" with
 *     t the step's communication point, and no further steps;
 *   - at the end "digest <hex>": FNV-1a 64 over the bits of every output at every step.
 *
 *   results LIB 2 GUID  START STOP STEP EVERY NVALUES VR [VR ...]
 *   results LIB 3 TOKEN START STOP STEP EVERY NVALUES VR [VR ...]
 *
 * Written by scripts/reference-results.sh (tests/data/results/) and run by
 * tests/python/test_reference_results.py, which compares with those files. Exit status:
 * 0, 2 (usage or load), 3 (instantiation), 4 (initialization), 5 (a step failed), 6 (Get). */
#include <dlfcn.h>
#include <inttypes.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../../benches/fmi3_bench.h"
#include "../../tests/common/fmi2_host.h"

static void logger2(void *env, const char *name, fmi2Status s, const char *cat, const char *msg, ...) {
    (void)env;
    if (s > fmi2OK) fprintf(stderr, "[%s][%d][%s] %s\n", name, s, cat, msg);
}

static void logger3(fmi3InstanceEnvironment env, fmi3Status s, fmi3String cat, fmi3String msg) {
    (void)env;
    if (s > fmi3OK) fprintf(stderr, "[%d][%s] %s\n", s, cat, msg);
}

static void *lookup(void *lib, const char *name) { return dlsym(lib, name); }

static uint64_t digest = 0xcbf29ce484222325u; /* FNV-1a 64 offset basis */

static void absorb(const double *v, size_t n) {
    for (size_t i = 0; i < n; i++) {
        uint64_t bits;
        memcpy(&bits, &v[i], sizeof bits);
        for (int b = 0; b < 8; b++) {
            digest ^= (bits >> (8 * b)) & 0xffu;
            digest *= 0x100000001b3u;
        }
    }
}

static void row(double t, const double *v, size_t n) {
    printf("%a", t);
    for (size_t i = 0; i < n; i++) printf(" %a", v[i]);
    printf("\n");
}

int main(int argc, char **argv) {
    if (argc < 10) {
        fprintf(stderr, "usage: %s LIB 2|3 GUID START STOP STEP EVERY NVALUES VR...\n", argv[0]);
        return 2;
    }
    void *lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        fprintf(stderr, "%s\n", dlerror());
        return 2;
    }
    int version = atoi(argv[2]);
    const char *guid = argv[3];
    double start = strtod(argv[4], NULL), stop = strtod(argv[5], NULL), h = strtod(argv[6], NULL);
    long every = atol(argv[7]);
    size_t nvalues = (size_t)atol(argv[8]);
    size_t nvr = (size_t)(argc - 9);
    unsigned *vr = malloc(nvr * sizeof *vr);
    double *val = malloc((nvalues ? nvalues : 1) * sizeof *val);
    if (!vr || !val || every <= 0 || h <= 0) return 2;
    for (size_t i = 0; i < nvr; i++) vr[i] = (unsigned)strtoul(argv[9 + i], NULL, 10);
    long n = (long)((stop - start) / h + 0.5);

    if (version == 2) {
        Fmi2Functions F;
        if (fmi2_host_load(&F, lookup, lib, stderr)) return 2;
        fmi2CallbackFunctions cb = {logger2, calloc, free, NULL, NULL};
        fmi2Component c = F.Instantiate("results", fmi2CoSimulation, guid, "", &cb, 0, 0);
        if (!c) return 3;
        if (F.SetupExperiment(c, 0, 0.0, start, 1, stop) || F.EnterInitializationMode(c) ||
            F.ExitInitializationMode(c))
            return 4;
        if (F.GetReal(c, vr, nvr, val) > fmi2Warning) return 6;
        row(start, val, nvalues);
        absorb(val, nvalues);
        for (long k = 0; k < n; k++) {
            fmi2Status st = F.DoStep(c, start + k * h, h, 1);
            if (st == fmi2Discard) {
                printf("stopped %a %d\n", start + k * h, (int)st);
                break;
            }
            if (st > fmi2Warning) {
                fprintf(stderr, "fmi2DoStep failed at step %ld\n", k);
                return 5;
            }
            if (F.GetReal(c, vr, nvr, val) > fmi2Warning) return 6;
            absorb(val, nvalues);
            if ((k + 1) % every == 0 || k + 1 == n) row(start + (k + 1) * h, val, nvalues);
        }
        F.Terminate(c);
        F.FreeInstance(c);
    } else if (version == 3) {
        Fmi3Functions F;
        if (fmi3_bench_load(&F, lib)) return 2;
        fmi3Instance c =
            F.InstantiateCoSimulation("results", guid, "", 0, 0, 0, 0, NULL, 0, NULL, logger3, NULL);
        if (!c) return 3;
        if (F.EnterInitializationMode(c, 0, 0.0, start, 1, stop) || F.ExitInitializationMode(c))
            return 4;
        if (F.GetFloat64(c, vr, nvr, val, nvalues) > fmi3Warning) return 6;
        row(start, val, nvalues);
        absorb(val, nvalues);
        for (long k = 0; k < n; k++) {
            fmi3Boolean event = 0, terminate = 0, early = 0;
            double last = 0;
            fmi3Status st = F.DoStep(c, start + k * h, h, 1, &event, &terminate, &early, &last);
            if (st > fmi3Warning) {
                fprintf(stderr, "fmi3DoStep failed at step %ld\n", k);
                return 5;
            }
            if (terminate) {
                /* FMI 3.0 without Event Mode: a model stop is a Warning with
                 * terminateSimulation at the last consistent point */
                if (F.GetFloat64(c, vr, nvr, val, nvalues) > fmi3Warning) return 6;
                absorb(val, nvalues);
                row(last, val, nvalues);
                printf("stopped %a %d\n", start + k * h, (int)st);
                break;
            }
            if (F.GetFloat64(c, vr, nvr, val, nvalues) > fmi3Warning) return 6;
            absorb(val, nvalues);
            if ((k + 1) % every == 0 || k + 1 == n) row(start + (k + 1) * h, val, nvalues);
        }
        F.Terminate(c);
        F.FreeInstance(c);
    } else {
        fprintf(stderr, "FMI version %d: 2 or 3\n", version);
        return 2;
    }
    printf("digest %016" PRIx64 "\n", digest);
    free(vr);
    free(val);
    return 0;
}
