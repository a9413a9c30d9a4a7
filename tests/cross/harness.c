/* Portable FMI 2.0 CS host for the cross-platform tests of servo-fmu: one source, built with
 * gcc (linux64), x86_64-w64-mingw32-gcc (win64, run under wine) and aarch64-linux-gnu-gcc
 * (run under qemu-aarch64). Driven by tests/cross/test_cross.py and scripts/bench-cross.sh.
 *
 *   harness check LIB MODEL_XML        every export present, the full lifecycle, a bad-input
 *                                      subset; one "check <what> ok|FAIL ..." line each
 *   harness run   LIB MODEL_XML        the default experiment (startTime..stopTime at stepSize):
 *                                      after initialization and after every step one line
 *                                      "r <t> <v1> <v2> ..." of every Real output, as the hex
 *                                      bits of the doubles (exact on every platform)
 *   harness bench LIB MODEL_XML H N    ns per fmi2DoStep(H) + fmi2GetReal(all Real outputs),
 *                                      median of 5 runs of N steps, wall and process CPU
 *                                      time: "ns_per_step <wall> cpu_ns_per_step <cpu>"
 *
 * MODEL_XML is the modelDescription.xml of the unzipped archive (GUID, Real inputs/outputs
 * and the default experiment are read from it). Exit status: 0 all fine, 1 a check failed,
 * 2 usage, load or symbol error. */
#define __USE_MINGW_ANSI_STDIO 1 /* C99 printf on mingw (PRIx64, %g) */
#define _POSIX_C_SOURCE 200809L
#include <inttypes.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef _WIN32
#include <windows.h>
typedef HMODULE Library;
static Library lib_open(const char *path) { return LoadLibraryA(path); }
static void *lib_sym(Library l, const char *name) { return (void *)GetProcAddress(l, name); }
static const char *lib_error(void) {
    static char buf[64];
    snprintf(buf, sizeof buf, "LoadLibrary error %lu", (unsigned long)GetLastError());
    return buf;
}
static double now_seconds(void) {
    LARGE_INTEGER f, c;
    QueryPerformanceFrequency(&f);
    QueryPerformanceCounter(&c);
    return (double)c.QuadPart / (double)f.QuadPart;
}
static double cpu_seconds(void) { /* user + kernel time of the process */
    FILETIME create, exit_, kernel, user;
    GetProcessTimes(GetCurrentProcess(), &create, &exit_, &kernel, &user);
    ULARGE_INTEGER k = {{kernel.dwLowDateTime, kernel.dwHighDateTime}};
    ULARGE_INTEGER u = {{user.dwLowDateTime, user.dwHighDateTime}};
    return 1e-7 * (double)(k.QuadPart + u.QuadPart);
}
#else
#include <dlfcn.h>
#include <time.h>
typedef void *Library;
static Library lib_open(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void *lib_sym(Library l, const char *name) { return dlsym(l, name); }
static const char *lib_error(void) { return dlerror(); }
static double now_seconds(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}
static double cpu_seconds(void) {
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}
#endif

#include "../common/fmi2_host.h"

#define OK fmi2OK
#define WARNING fmi2Warning
#define DISCARD fmi2Discard
#define ERR fmi2Error

static Fmi2Functions F;

/* ---- logger: keeps the last message and counts errors ---------------------------------- */
static char last_message[1024];
static char last_instance[128];
static long n_messages, n_error_messages;

static void logger(void *env, const char *instance, fmi2Status status, const char *category,
                   const char *message, ...) {
    (void)env;
    (void)category;
    n_messages++;
    if (status >= ERR) n_error_messages++;
    snprintf(last_message, sizeof last_message, "%s", message ? message : "(NULL)");
    snprintf(last_instance, sizeof last_instance, "%s", instance ? instance : "(NULL)");
    if (getenv("HARNESS_VERBOSE")) fprintf(stderr, "[%s %d] %s\n", last_instance, status, last_message);
}

static const fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};

/* ---- model description ----------------------------------------------------------------- */
#define MAX_VARS 128
typedef struct {
    char id[128], guid[128];
    fmi2ValueReference in[MAX_VARS], out[MAX_VARS];
    char out_name[MAX_VARS][64];
    size_t n_in, n_out;
    double start, stop, step;
} Model;

/* Attribute `attr` of the element starting at `from` (up to its '>'), into out. */
static int attribute(const char *from, const char *attr, char *out, size_t cap) {
    char key[64];
    snprintf(key, sizeof key, " %s=\"", attr);
    const char *end = strchr(from, '>');
    const char *p = strstr(from, key);
    out[0] = 0;
    if (!p || !end || p > end) return 0;
    p += strlen(key);
    const char *q = strchr(p, '"');
    if (!q) return 0;
    size_t n = (size_t)(q - p) < cap - 1 ? (size_t)(q - p) : cap - 1;
    memcpy(out, p, n);
    out[n] = 0;
    return 1;
}

static int load_model(const char *path, Model *m) {
    char *xml = fmi2_host_read_text(path);
    if (!xml) return 0;
    memset(m, 0, sizeof *m);
    char buf[64];
    const char *root = strstr(xml, "<fmiModelDescription");
    const char *cs = strstr(xml, "<CoSimulation");
    if (!root || !cs) { free(xml); return 0; }
    attribute(root, "guid", m->guid, sizeof m->guid);
    attribute(cs, "modelIdentifier", m->id, sizeof m->id);
    m->start = 0.0; m->stop = 1.0; m->step = 1e-3;
    const char *de = strstr(xml, "<DefaultExperiment");
    if (de) {
        if (attribute(de, "startTime", buf, sizeof buf)) m->start = atof(buf);
        if (attribute(de, "stopTime", buf, sizeof buf)) m->stop = atof(buf);
        if (attribute(de, "stepSize", buf, sizeof buf)) m->step = atof(buf);
    }
    for (const char *p = strstr(xml, "<ScalarVariable"); p; p = strstr(p + 1, "<ScalarVariable")) {
        const char *q = strstr(p, "</ScalarVariable>");
        const char *real = strstr(p, "<Real");
        if (!q || !real || real > q) continue;
        char vr[32], causality[32], name[64];
        attribute(p, "valueReference", vr, sizeof vr);
        attribute(p, "causality", causality, sizeof causality);
        attribute(p, "name", name, sizeof name);
        if (!strcmp(causality, "input") && m->n_in < MAX_VARS) m->in[m->n_in++] = (fmi2ValueReference)atoi(vr);
        if (!strcmp(causality, "output") && m->n_out < MAX_VARS) {
            snprintf(m->out_name[m->n_out], sizeof m->out_name[0], "%s", name);
            m->out[m->n_out++] = (fmi2ValueReference)atoi(vr);
        }
    }
    free(xml);
    return m->guid[0] && m->id[0];
}

/* ---- checks ---------------------------------------------------------------------------- */
static long n_checks, n_failed;

static void check(int ok, const char *what, const char *fmt, ...) {
    n_checks++;
    if (ok) {
        printf("check %s ok\n", what);
        return;
    }
    n_failed++;
    printf("check %s FAIL ", what);
    va_list ap;
    va_start(ap, fmt);
    vprintf(fmt, ap);
    va_end(ap);
    printf("\n");
}

/* The last logged message names `needle` (a function or variable name). */
static int logged(const char *needle) { return strstr(last_message, needle) != NULL; }

static fmi2Component instantiate(const Model *m, const char *name) {
    return F.Instantiate(name, 1, m->guid, "file:///tmp/resources", &callbacks, 0, 0);
}

static int init(const Model *m, fmi2Component c) {
    return F.SetupExperiment(c, 0, 0.0, m->start, 0, 0.0) == OK && F.EnterInitializationMode(c) == OK &&
           F.ExitInitializationMode(c) <= WARNING;
}

/* n steps of h from t; returns the last status (stops at the first one above Warning). */
static fmi2Status steps(fmi2Component c, double t0, double h, int n) {
    fmi2Status s = OK;
    for (int k = 0; k < n && s <= WARNING; k++) s = F.DoStep(c, t0 + k * h, h, 1);
    return s;
}

static int same_outputs(const Model *m, fmi2Component a, fmi2Component b) {
    double va[MAX_VARS], vb[MAX_VARS];
    if (F.GetReal(a, m->out, m->n_out, va) > WARNING || F.GetReal(b, m->out, m->n_out, vb) > WARNING) return 0;
    return memcmp(va, vb, m->n_out * sizeof va[0]) == 0;
}

static int do_check(const Model *m, Library lib) {
    /* every FMI 2.0 CS function is exported */
    size_t present = 0;
    for (size_t i = 0; i < FMI2_N_FUNCTIONS; i++) {
        if (lib_sym(lib, FMI2_FUNCTION_NAMES[i])) present++;
        else printf("missing symbol %s\n", FMI2_FUNCTION_NAMES[i]);
    }
    check(present == FMI2_N_FUNCTIONS, "exports", "%zu of %zu FMI 2.0 functions", present, FMI2_N_FUNCTIONS);
    check(!strcmp(F.GetTypesPlatform(), "default"), "types-platform", "%s", F.GetTypesPlatform());
    check(!strcmp(F.GetVersion(), "2.0"), "version", "%s", F.GetVersion());

    /* lifecycle: instantiate, log categories, initialize, step, read */
    fmi2Component a = instantiate(m, "cross-a");
    check(a != NULL, "instantiate", "NULL (%s)", last_message);
    if (!a) return 1;
    const char *cats[] = {"logStatusError"};
    check(F.SetDebugLogging(a, 1, 1, cats) == OK, "set-debug-logging", "");
    check(init(m, a), "initialize", "%s", last_message);
    double h = m->step, t = m->start;
    check(steps(a, t, h, 20) == OK, "do-step", "%s", last_message);
    t += 20 * h;
    double out[MAX_VARS];
    fmi2Status s = F.GetReal(a, m->out, m->n_out, out);
    int finite = 1;
    for (size_t i = 0; i < m->n_out; i++) finite &= isfinite(out[i]) != 0;
    check(s == OK && finite, "get-real", "status %d", s);
    double last_t = -1;
    check(F.GetRealStatus(a, 2 /* fmi2LastSuccessfulTime */, &last_t) == OK &&
              fabs(last_t - t) < 1e-9 * (1 + fabs(t)),
          "last-successful-time", "%.17g vs %.17g", last_t, t);
    fmi2Boolean terminated = 1;
    check(F.GetBooleanStatus(a, 3 /* fmi2Terminated */, &terminated) == OK && !terminated,
          "terminated-status", "%d", terminated);

    /* FMU state: get, step on, restore, repeat: the same numbers; serialize round trip */
    fmi2FMUstate st = NULL, st2 = NULL;
    check(F.GetFMUstate(a, &st) == OK && st, "get-fmu-state", "");
    fmi2Component b = instantiate(m, "cross-b");
    check(b && init(m, b), "second-instance", "%s", last_message);
    size_t size = 0;
    check(F.SerializedFMUstateSize(a, st, &size) == OK && size > 0, "serialized-size", "%zu", size);
    char *img = malloc(size ? size : 1);
    check(F.SerializeFMUstate(a, st, img, size) == OK, "serialize", "");
    check(F.DeSerializeFMUstate(b, img, size, &st2) == OK && st2, "deserialize", "%s", last_message);
    check(F.SetFMUstate(b, st2) == OK, "set-deserialized-state", "%s", last_message);
    check(steps(a, t, h, 10) == OK && steps(b, t, h, 10) == OK && same_outputs(m, a, b),
          "restored-state-steps-identically", "");
    check(F.SetFMUstate(a, st) == OK && steps(a, t, h, 10) == OK && same_outputs(m, a, b),
          "set-fmu-state", "");
    check(F.FreeFMUstate(b, &st2) == OK && st2 == NULL, "free-fmu-state", "");

    /* bad input: each call fails with a message naming the function (and the value) */
    fmi2ValueReference unknown = 999999;
    double v = 0, nan = NAN;
    s = F.GetReal(a, &unknown, 1, &v);
    check(s == ERR && logged("fmi2GetReal") && logged("999999"), "bad-unknown-vr", "status %d: %s", s,
          last_message);
    check(F.Reset(a) == OK && init(m, a), "reset-after-error", "%s", last_message);
    if (m->n_in) {
        s = F.SetReal(a, m->in, 1, &nan);
        check(s == ERR && logged("fmi2SetReal") && (logged("NaN") || logged("nan")), "bad-nan-input",
              "status %d: %s", s, last_message);
        check(F.Reset(a) == OK && init(m, a), "reset-after-nan", "%s", last_message);
    }
    s = F.DoStep(a, m->start + 123.0, h, 1);
    check(s == ERR && logged("fmi2DoStep"), "bad-communication-point", "status %d: %s", s, last_message);
    check(F.Reset(a) == OK && init(m, a), "reset-after-bad-time", "%s", last_message);
    s = F.DoStep(a, m->start, -h, 1);
    check(s == ERR && logged("fmi2DoStep"), "bad-negative-step", "status %d: %s", s, last_message);
    check(F.Reset(a) == OK && init(m, a), "reset-after-negative-step", "%s", last_message);
    s = F.SetReal(a, NULL, 1, NULL);
    check(s == ERR && logged("fmi2SetReal"), "bad-null-arrays", "status %d: %s", s, last_message);
    check(F.Reset(a) == OK && init(m, a), "reset-after-null", "%s", last_message);
    s = F.EnterInitializationMode(a);
    check(s == ERR && logged("fmi2EnterInitializationMode"), "bad-illegal-call", "status %d: %s", s,
          last_message);
    check(F.Reset(a) == OK && init(m, a), "reset-after-illegal-call", "%s", last_message);
    img[size / 2] ^= 0x55;
    fmi2FMUstate junk = NULL;
    s = F.DeSerializeFMUstate(a, img, size, &junk);
    check(s == ERR && junk == NULL && logged("fmi2DeSerializeFMUstate"), "bad-corrupt-image",
          "status %d: %s", s, last_message);
    free(img);
    check(F.Reset(a) == OK && init(m, a) && steps(a, m->start, h, 5) == OK, "usable-after-errors", "%s",
          last_message);
    check(F.Instantiate("x", 1, "{wrong}", "", &callbacks, 0, 0) == NULL && logged("GUID"),
          "bad-guid", "%s", last_message);
    /* an fmuType that is neither fmi2ModelExchange (0) nor fmi2CoSimulation (1) */
    check(F.Instantiate("x", 7, m->guid, "", &callbacks, 0, 0) == NULL && logged("fmuType"),
          "bad-fmu-type", "%s", last_message);
    check(F.DoStep(NULL, 0.0, h, 1) >= ERR, "null-instance", "");
    F.FreeInstance(NULL);

    check(F.Terminate(a) == OK, "terminate", "%s", last_message);
    check(F.Terminate(b) == OK, "terminate-b", "%s", last_message);
    F.FreeInstance(a); /* also frees st */
    F.FreeInstance(b);
    printf("checks %ld failed %ld messages %ld errors-logged %ld\n", n_checks, n_failed, n_messages,
           n_error_messages);
    return n_failed ? 1 : 0;
}

static void print_bits(double x) {
    uint64_t u;
    memcpy(&u, &x, sizeof u);
    printf(" %016" PRIx64, u);
}

static int do_run(const Model *m) {
    fmi2Component c = instantiate(m, "cross-run");
    if (!c || !init(m, c)) {
        fprintf(stderr, "%s: initialization failed: %s\n", m->id, last_message);
        return 1;
    }
    long n = lround((m->stop - m->start) / m->step);
    printf("run %s steps %ld step %.17g outputs", m->id, n, m->step);
    for (size_t i = 0; i < m->n_out; i++) printf(" %s", m->out_name[i]);
    printf("\n");
    double v[MAX_VARS];
    fmi2Status s = OK;
    for (long k = 0; k <= n; k++) {
        double t = m->start + (double)k * m->step;
        if (k > 0) {
            s = F.DoStep(c, m->start + (double)(k - 1) * m->step, m->step, 1);
            if (s > WARNING) {
                printf("stopped at t=%.17g status %d: %s\n", t, s, last_message);
                break;
            }
        }
        if (F.GetReal(c, m->out, m->n_out, v) > WARNING) {
            printf("stopped: fmi2GetReal failed: %s\n", last_message);
            s = ERR;
            break;
        }
        printf("r");
        print_bits(t);
        for (size_t i = 0; i < m->n_out; i++) print_bits(v[i]);
        printf("\n");
    }
    F.Terminate(c);
    F.FreeInstance(c);
    printf("end %s status %d\n", m->id, s);
    return s > WARNING;
}

static int cmp_double(const void *a, const void *b) {
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static int do_bench(const Model *m, double h, long n) {
    double runs[5], cpu[5], sink = 0, v[MAX_VARS];
    for (int r = 0; r < 5; r++) {
        fmi2Component c = instantiate(m, "cross-bench");
        if (!c || !init(m, c)) return 1;
        double t0 = now_seconds(), c0 = cpu_seconds();
        for (long k = 0; k < n; k++) {
            if (F.DoStep(c, m->start + (double)k * h, h, 1) > WARNING) {
                fprintf(stderr, "fmi2DoStep failed at step %ld: %s\n", k, last_message);
                return 1;
            }
            F.GetReal(c, m->out, m->n_out, v);
            sink += v[0];
        }
        runs[r] = (now_seconds() - t0) * 1e9 / (double)n;
        cpu[r] = (cpu_seconds() - c0) * 1e9 / (double)n;
        F.FreeInstance(c);
    }
    qsort(runs, 5, sizeof runs[0], cmp_double);
    qsort(cpu, 5, sizeof cpu[0], cmp_double);
    /* CPU time of the process: less disturbed than wall time on a shared machine */
    printf("ns_per_step %.1f cpu_ns_per_step %.1f\n", runs[2], cpu[2]);
    fprintf(stderr, "(checksum %g)\n", sink);
    return 0;
}

static void *lookup(void *lib, const char *name) { return lib_sym((Library)lib, name); }

int main(int argc, char **argv) {
    if (argc < 4 || (!strcmp(argv[1], "bench") && argc < 6)) {
        fprintf(stderr, "usage: %s check|run LIB XML | bench LIB XML H N\n", argv[0]);
        return 2;
    }
    setvbuf(stdout, NULL, _IOFBF, 1 << 16);
    Library lib = lib_open(argv[2]);
    if (!lib) {
        fprintf(stderr, "cannot load %s: %s\n", argv[2], lib_error());
        return 2;
    }
    if (fmi2_host_load(&F, lookup, (void *)lib, stderr)) return 2;
    Model m;
    if (!load_model(argv[3], &m)) {
        fprintf(stderr, "%s: no GUID / modelIdentifier found\n", argv[3]);
        return 2;
    }
    int rc;
    if (!strcmp(argv[1], "check")) rc = do_check(&m, lib);
    else if (!strcmp(argv[1], "run")) rc = do_run(&m);
    else if (!strcmp(argv[1], "bench")) rc = do_bench(&m, atof(argv[4]), atol(argv[5]));
    else {
        fprintf(stderr, "unknown mode %s\n", argv[1]);
        rc = 2;
    }
    fflush(stdout);
    return rc;
}
