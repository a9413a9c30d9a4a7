/* Freed instances and FMU states are refused by the shipped library: run under the
 * allocator of tools/memcheck/nofree.c (LD_PRELOAD), which never touches or reuses freed
 * memory, so the only thing that can make a freed pointer fail the library's cookie check is
 * the library itself clearing the cookie in its drop code. (With the clear optimised away, a
 * call on the freed instance would find it intact and run.)
 *
 *   LD_PRELOAD=nofree.so freed_pointers <libservo_fmu.so> <guid>
 *
 * Checks, for FMI 2.0 and FMI 3.0: after fmi2FreeInstance / fmi3FreeInstance the first word
 * of the freed instance is 0 and fmi2DoStep / fmi3DoStep on it return Error; after
 * fmi2FreeFMUstate / fmi3FreeFMUState (and for a state freed with its instance) the first word
 * of the freed state is 0 and fmi2SetFMUstate / fmi3SetFMUState of it (on a live instance)
 * return Error. Also that the allocator is the one in charge (a freed block keeps its bytes).
 * Exit status: 0 all held, 1 a check failed, 2 setup failed.
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../../tests/common/fmi2_host.h"

typedef void *fmi3Instance;
typedef void *fmi3FMUState;
typedef int fmi3Status; /* fmi3OK = 0 ... fmi3Error = 3 */
typedef fmi3Instance (*Inst3)(const char *, const char *, const char *, bool, bool, bool, bool,
                              const unsigned *, size_t, void *, void *, void *);
typedef fmi3Status (*Enter3)(fmi3Instance, bool, double, double, bool, double);
typedef fmi3Status (*Call3)(fmi3Instance);
typedef fmi3Status (*DoStep3)(fmi3Instance, double, double, bool, bool *, bool *, bool *,
                              double *);
typedef fmi3Status (*State3)(fmi3Instance, fmi3FMUState *);
typedef fmi3Status (*SetState3)(fmi3Instance, fmi3FMUState);
typedef void (*Free3)(fmi3Instance);

static int failures;

#define CHECK(cond, ...)                                                                    \
    do {                                                                                    \
        if (cond) {                                                                         \
            printf("  ok: ");                                                               \
        } else {                                                                            \
            printf("  FAILED (%s): ", #cond);                                               \
            failures++;                                                                     \
        }                                                                                   \
        printf(__VA_ARGS__);                                                                \
        printf("\n");                                                                       \
    } while (0)

static uint64_t first_word(const void *p) { return *(const volatile uint64_t *)p; }

static void *sym(void *lib, const char *name) {
    void *p = dlsym(lib, name);
    if (!p) {
        fprintf(stderr, "missing symbol %s\n", name);
        exit(2);
    }
    return p;
}

static void *lookup(void *lib, const char *name) { return dlsym(lib, name); }

int main(int argc, char **argv) {
    if (argc != 3) {
        fprintf(stderr, "usage: %s <libservo_fmu.so> <guid>\n", argv[0]);
        return 2;
    }
    /* the allocator in charge keeps freed bytes (else the check below proves nothing) */
    uint64_t *probe = malloc(64);
    probe[0] = 0x1122334455667788u;
    void (*volatile release)(void *) = free; /* a deliberate use after free below */
    release(probe);
    if (first_word(probe) != 0x1122334455667788u) {
        fprintf(stderr, "freed_pointers: the allocator reuses freed memory: run it with "
                        "LD_PRELOAD=<nofree.so> (tools/memcheck/nofree.c)\n");
        return 2;
    }
    void *lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        fprintf(stderr, "dlopen: %s\n", dlerror());
        return 2;
    }
    Fmi2Functions F;
    if (fmi2_host_load(&F, lookup, lib, stderr)) return 2;
    const char *guid = argv[2];

    printf("FMI 2.0 (%s)\n", argv[1]);
    fmi2Component c = F.Instantiate("freed", fmi2CoSimulation, guid, NULL, NULL, 0, 0);
    fmi2Component live = F.Instantiate("live", fmi2CoSimulation, guid, NULL, NULL, 0, 0);
    if (!c || !live) {
        fprintf(stderr, "fmi2Instantiate failed (GUID %s)\n", guid);
        return 2;
    }
    for (fmi2Component x = c;; x = live) {
        if (F.SetupExperiment(x, 0, 0, 0, 0, 0) || F.EnterInitializationMode(x) ||
            F.ExitInitializationMode(x) || F.DoStep(x, 0.0, 1e-3, 1)) {
            fprintf(stderr, "fmi2: initialization or the first step failed\n");
            return 2;
        }
        if (x == live) break;
    }
    fmi2FMUstate s = NULL, s_kept = NULL, s_of_freed = NULL;
    if (F.GetFMUstate(live, &s) || F.GetFMUstate(live, &s_kept) || F.GetFMUstate(c, &s_of_freed)) {
        fprintf(stderr, "fmi2GetFMUstate failed\n");
        return 2;
    }
    CHECK(F.SetFMUstate(live, s) == fmi2OK, "fmi2SetFMUstate of a live state: OK");
    fmi2FMUstate stale = s;
    CHECK(F.FreeFMUstate(live, &s) == fmi2OK && s == NULL, "fmi2FreeFMUstate");
    CHECK(first_word(stale) == 0, "the freed state's cookie is cleared (first word %#llx)",
          (unsigned long long)first_word(stale));
    CHECK(F.SetFMUstate(live, stale) == fmi2Error, "fmi2SetFMUstate of the freed state: Error");
    CHECK(F.Reset(live) == fmi2OK, "the live instance still works after the refusal (Reset)");
    CHECK(F.SetFMUstate(live, s_kept) == fmi2OK, "and restores a live state");
    F.FreeInstance(c); /* frees s_of_freed with it */
    CHECK(first_word(c) == 0, "the freed instance's cookie is cleared (first word %#llx)",
          (unsigned long long)first_word(c));
    CHECK(F.DoStep(c, 1e-3, 1e-3, 1) == fmi2Error, "fmi2DoStep on the freed instance: Error");
    CHECK(first_word(s_of_freed) == 0, "a state freed with its instance: cookie cleared");
    CHECK(F.SetFMUstate(live, s_of_freed) == fmi2Error,
          "fmi2SetFMUstate of a state freed with its instance: Error");
    F.FreeInstance(live);

    printf("FMI 3.0\n");
    Inst3 inst3 = (Inst3)sym(lib, "fmi3InstantiateCoSimulation");
    Enter3 enter3 = (Enter3)sym(lib, "fmi3EnterInitializationMode");
    Call3 exit3 = (Call3)sym(lib, "fmi3ExitInitializationMode");
    DoStep3 step3 = (DoStep3)sym(lib, "fmi3DoStep");
    State3 get3 = (State3)sym(lib, "fmi3GetFMUState");
    SetState3 set3 = (SetState3)sym(lib, "fmi3SetFMUState");
    State3 free_state3 = (State3)sym(lib, "fmi3FreeFMUState");
    Free3 free3 = (Free3)sym(lib, "fmi3FreeInstance");
    fmi3Instance a = inst3("freed3", guid, NULL, 0, 0, 0, 0, NULL, 0, NULL, NULL, NULL);
    fmi3Instance b = inst3("live3", guid, NULL, 0, 0, 0, 0, NULL, 0, NULL, NULL, NULL);
    if (!a || !b) {
        fprintf(stderr, "fmi3InstantiateCoSimulation failed\n");
        return 2;
    }
    bool ev, term, early;
    double last;
    for (fmi3Instance x = a;; x = b) {
        if (enter3(x, 0, 0, 0, 0, 0) || exit3(x) ||
            step3(x, 0.0, 1e-3, 0, &ev, &term, &early, &last)) {
            fprintf(stderr, "fmi3: initialization or the first step failed\n");
            return 2;
        }
        if (x == b) break;
    }
    fmi3FMUState s3 = NULL;
    if (get3(b, &s3)) return 2;
    fmi3FMUState stale3 = s3;
    CHECK(free_state3(b, &s3) == 0 && s3 == NULL, "fmi3FreeFMUState");
    CHECK(first_word(stale3) == 0, "the freed state's cookie is cleared");
    CHECK(set3(b, stale3) == 3, "fmi3SetFMUState of the freed state: fmi3Error");
    free3(a);
    CHECK(first_word(a) == 0, "the freed instance's cookie is cleared (first word %#llx)",
          (unsigned long long)first_word(a));
    CHECK(step3(a, 1e-3, 1e-3, 0, &ev, &term, &early, &last) == 3,
          "fmi3DoStep on the freed instance: fmi3Error");
    free3(b);
    printf("freed pointers: %s\n", failures ? "FAILED" : "all refused");
    return failures ? 1 : 0;
}
