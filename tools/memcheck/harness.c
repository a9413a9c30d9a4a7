/* Memory-check harness for the FMUs of servo-fmu (run under valgrind memcheck by
 * scripts/memcheck.sh).
 *
 *   harness <libservo_fmu.so> <rounds> <steps> <modelDescription.xml>...
 *
 * For every model description given it dlopens the library (as an importer does), reads the
 * GUID and the value references of the Real inputs and outputs from the XML, and per round:
 * instantiates two instances, initialises them, runs <steps> steps with changing inputs and
 * reads every output, takes / restores / overwrites FMU states, serializes and deserializes
 * them (new and into an existing state), hands a state to the other instance, provokes error
 * paths (unknown value reference, wrong time, NULL arrays, junk images, wrong GUID), resets,
 * runs again, terminates and frees (one FMU state is deliberately left for fmi2FreeInstance).
 * HARNESS_DLCLOSE=1 also unloads the library at the end (see the note in main).
 * Prints a summary; exits non-zero if any call returned an unexpected status.
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../../tests/common/fmi2_host.h"

static Fmi2Functions F;

static long n_messages, n_errors_logged, n_failures, n_instances, n_steps, n_states, n_images;

static void logger(void *env, const char *name, fmi2Status status, const char *category,
                   const char *message, ...) {
    (void)env;
    if (!name || !category || !message) {
        fprintf(stderr, "logger: NULL string argument\n");
        n_failures++;
        return;
    }
    n_messages++;
    if (status >= 3) n_errors_logged++;
    if (getenv("HARNESS_VERBOSE")) fprintf(stderr, "[%s %d %s] %s\n", name, status, category, message);
}

static const fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};

#define EXPECT(cond, ...)                                                     \
    do {                                                                      \
        if (!(cond)) {                                                        \
            fprintf(stderr, "%s:%d: expectation failed: %s: ", __FILE__, __LINE__, #cond); \
            fprintf(stderr, __VA_ARGS__);                                     \
            fprintf(stderr, "\n");                                            \
            n_failures++;                                                     \
        }                                                                     \
    } while (0)

typedef struct {
    char name[128];
    char guid[128];
    fmi2ValueReference in[64], out[64];
    size_t n_in, n_out;
    double h;
    size_t nx, nz; /* Model Exchange: continuous states, event indicators */
    int out_order;  /* maxOutputDerivativeOrder of <CoSimulation> */
    int directional; /* providesDirectionalDerivative of <CoSimulation> */
} Model;

/* The value of attribute `attr` inside [from, to), copied into out (empty if absent). */
static void attribute(const char *from, const char *to, const char *attr, char *out, size_t cap) {
    char key[64];
    snprintf(key, sizeof key, " %s=\"", attr);
    out[0] = 0;
    const char *p = strstr(from, key);
    if (!p || p >= to) return;
    p += strlen(key);
    const char *q = strchr(p, '"');
    size_t n = (size_t)(q - p) < cap - 1 ? (size_t)(q - p) : cap - 1;
    memcpy(out, p, n);
    out[n] = 0;
}

static int load_model(const char *path, Model *m) {
    char *xml = fmi2_host_read_text(path);
    if (!xml) return 0;
    memset(m, 0, sizeof *m);
    const char *root = strstr(xml, "<fmiModelDescription");
    const char *end = root ? strchr(root, '>') : NULL;
    if (!end) { free(xml); return 0; }
    attribute(root, end, "guid", m->guid, sizeof m->guid);
    attribute(root, end, "modelName", m->name, sizeof m->name);
    char buf[64];
    attribute(root, end, "numberOfEventIndicators", buf, sizeof buf);
    m->nz = (size_t)atoi(buf);
    for (const char *p = strstr(xml, " derivative=\""); p; p = strstr(p + 1, " derivative=\"")) m->nx++;
    const char *cs = strstr(xml, "<CoSimulation");
    if (cs) {
        attribute(cs, strchr(cs, '>'), "maxOutputDerivativeOrder", buf, sizeof buf);
        m->out_order = atoi(buf);
        attribute(cs, strchr(cs, '>'), "providesDirectionalDerivative", buf, sizeof buf);
        m->directional = !strcmp(buf, "true");
    }
    const char *de = strstr(xml, "<DefaultExperiment");
    m->h = 1e-3;
    if (de) {
        attribute(de, strchr(de, '>'), "stepSize", buf, sizeof buf);
        if (buf[0]) m->h = atof(buf);
    }
    for (const char *p = strstr(xml, "<ScalarVariable"); p; p = strstr(p + 1, "<ScalarVariable")) {
        const char *q = strstr(p, "</ScalarVariable>");
        if (!q) break;
        char vr[32], causality[32];
        attribute(p, q, "valueReference", vr, sizeof vr);
        attribute(p, q, "causality", causality, sizeof causality);
        const char *real = strstr(p, "<Real");
        if (!real || real > q) continue;
        if (!strcmp(causality, "input") && m->n_in < 64) m->in[m->n_in++] = (fmi2ValueReference)atoi(vr);
        if (!strcmp(causality, "output") && m->n_out < 64) m->out[m->n_out++] = (fmi2ValueReference)atoi(vr);
    }
    free(xml);
    return m->guid[0] != 0;
}

static fmi2Component instantiate(const Model *m, const char *name) {
    fmi2Component c = F.Instantiate(name, 1, m->guid, "file:///tmp/a%20dir/resources", &callbacks, 0, 0);
    EXPECT(c != NULL, "%s: fmi2Instantiate returned NULL", m->name);
    if (c) n_instances++;
    return c;
}

static void init(const Model *m, fmi2Component c) {
    EXPECT(F.SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) == 0, "%s setup", m->name);
    EXPECT(F.EnterInitializationMode(c) == 0, "%s enter", m->name);
    EXPECT(F.ExitInitializationMode(c) <= 1, "%s exit", m->name);
}

/* Runs n steps from t, setting the inputs (small excursions) and reading every output. */
static double run(const Model *m, fmi2Component c, double t, int n) {
    double in[64], out[64];
    for (int k = 0; k < n; k++) {
        for (size_t i = 0; i < m->n_in; i++) in[i] = 1e-3 * sin(10.0 * t + (double)i);
        if (m->n_in) EXPECT(F.SetReal(c, m->in, m->n_in, in) == 0, "%s SetReal", m->name);
        fmi2Status s = F.DoStep(c, t, m->h, 0);
        EXPECT(s <= 1, "%s DoStep at t=%g: %d", m->name, t, s);
        n_steps++;
        t += m->h;
        EXPECT(F.GetReal(c, m->out, m->n_out, out) <= 1, "%s GetReal", m->name);
        for (size_t i = 0; i < m->n_out; i++) EXPECT(isfinite(out[i]), "%s output %zu", m->name, i);
        /* the derivative functions: the Jacobian of the outputs along the first input, the
         * first output's time derivative, an input derivative */
        if (m->directional && m->n_in) {
            double seed = 1.0;
            EXPECT(F.GetDirectionalDerivative(c, m->out, m->n_out, m->in, 1, &seed, out) == 0,
                   "%s GetDirectionalDerivative", m->name);
        }
        if (m->out_order >= 1 && m->n_out) {
            fmi2Integer order = 1;
            EXPECT(F.GetRealOutputDerivatives(c, m->out, 1, &order, out) == 0,
                   "%s GetRealOutputDerivatives", m->name);
            if (m->n_in) {
                double rate = 1e-3;
                EXPECT(F.SetRealInputDerivatives(c, m->in, 1, &order, &rate) == 0,
                       "%s SetRealInputDerivatives", m->name);
            }
        }
    }
    return t;
}

static void one_round(const Model *m, int steps) {
    fmi2Component a = instantiate(m, "memcheck-a");
    fmi2Component b = instantiate(m, "memcheck-a"); /* same name: independent instances */
    if (!a || !b) return;
    const char *cats[] = {"logEvents", "no-such-category"};
    EXPECT(F.SetDebugLogging(a, 1, 2, cats) == 1, "unknown category: warning");
    init(m, a);
    init(m, b);
    double t = run(m, a, 0.0, steps / 2);

    /* FMU states: new, restore, overwrite; one is left for FreeInstance to free */
    fmi2FMUstate s1 = NULL, s2 = NULL, leak_me = NULL;
    EXPECT(F.GetFMUstate(a, &s1) == 0 && s1, "GetFMUstate");
    EXPECT(F.GetFMUstate(a, &leak_me) == 0, "GetFMUstate");
    n_states += 2;
    double t1 = t;
    t = run(m, a, t, steps / 4);
    EXPECT(F.SetFMUstate(a, s1) == 0, "SetFMUstate");
    t = run(m, a, t1, steps / 4);
    EXPECT(F.GetFMUstate(a, &s1) == 0, "GetFMUstate overwrite");

    /* serialize, deserialize new and into an existing state */
    size_t size = 0;
    EXPECT(F.SerializedFMUstateSize(a, s1, &size) == 0 && size > 0, "size");
    char *img = malloc(size);
    EXPECT(F.SerializeFMUstate(a, s1, img, size) == 0, "serialize");
    EXPECT(F.SerializeFMUstate(a, s1, img, size - 1) == 3, "serialize with the wrong size");
    EXPECT(F.DeSerializeFMUstate(a, img, size, &s2) == 0 && s2, "deserialize new");
    EXPECT(F.DeSerializeFMUstate(b, img, size, &s1) == 0, "deserialize into a state of a");
    n_images += 2;
    EXPECT(F.SetFMUstate(b, s2) == 0, "b restores a state of a");
    double tb = run(m, b, t, steps / 8);
    (void)tb;
    img[size / 2] ^= 0x55; /* corrupt: refused with a message */
    fmi2FMUstate junk = NULL;
    EXPECT(F.DeSerializeFMUstate(b, img, size, &junk) == 3 && junk == NULL, "junk image");
    free(img);
    EXPECT(F.FreeFMUstate(b, &s2) == 3, "b may not free a's state");
    EXPECT(F.FreeFMUstate(a, &s2) == 0 && s2 == NULL, "FreeFMUstate");
    n_states++;

    /* error paths (each logs a message and moves to state Error) */
    fmi2ValueReference unknown = 100000;
    double v;
    EXPECT(F.GetReal(a, &unknown, 1, &v) == 3, "unknown vr");
    EXPECT(F.Reset(a) == 0, "reset");
    init(m, a);
    EXPECT(F.DoStep(a, 123.0, m->h, 0) == 3, "wrong time");
    EXPECT(F.SetReal(a, NULL, 1, NULL) == 3, "NULL arrays");
    EXPECT(F.Reset(a) == 0, "reset");
    init(m, a);
    run(m, a, 0.0, steps / 4);
    EXPECT(F.Terminate(a) == 0, "terminate");
    F.FreeInstance(a); /* frees s1 and leak_me */
    EXPECT(F.Reset(b) == 0, "reset b (in state Error after the refused calls)");
    init(m, b);
    run(m, b, 0.0, steps / 8);
    EXPECT(F.Terminate(b) == 0, "terminate");
    F.FreeInstance(b);

    /* a wrong GUID, and NULL callbacks */
    EXPECT(F.Instantiate("x", 1, "{wrong}", NULL, &callbacks, 0, 0) == NULL, "wrong GUID");
    fmi2Component q = F.Instantiate("quiet", 1, m->guid, NULL, NULL, 0, 0);
    EXPECT(q != NULL, "NULL callbacks");
    if (q) {
        n_instances++;
        EXPECT(F.DoStep(q, 0.0, 1.0, 0) == 3, "illegal call without a logger");
        F.FreeInstance(q);
    }
    F.FreeInstance(NULL);
}

/* Model Exchange: explicit Euler (a stable step), events, FMU states, errors, reset. */
static void me_round(const Model *m, int steps) {
    if (m->nx == 0) return;
    fmi2Component c = F.Instantiate("memcheck-me", 0, m->guid, NULL, &callbacks, 0, 0);
    EXPECT(c != NULL, "%s: ME fmi2Instantiate returned NULL", m->name);
    if (!c) return;
    n_instances++;
    double *x = calloc(m->nx + 1, sizeof *x), *dx = calloc(m->nx + 1, sizeof *dx);
    double *z = calloc(m->nz + 1, sizeof *z);
    fmi2EventInfo info;
    for (int pass = 0; pass < 2; pass++) {
        init(m, c);
        EXPECT(F.NewDiscreteStates(c, &info) <= 1 && !info.terminateSimulation, "%s NewDiscreteStates", m->name);
        EXPECT(F.EnterContinuousTimeMode(c) == 0, "%s EnterContinuousTimeMode", m->name);
        EXPECT(F.GetNominalsOfContinuousStates(c, x, m->nx) == 0, "%s nominals", m->name);
        double t = 0.0, h = 1e-6;
        for (int k = 0; k < steps; k++) {
            EXPECT(F.GetContinuousStates(c, x, m->nx) == 0, "%s GetContinuousStates", m->name);
            EXPECT(F.GetDerivatives(c, dx, m->nx) == 0, "%s GetDerivatives", m->name);
            for (size_t i = 0; i < m->nx; i++) x[i] += h * dx[i];
            t += h;
            EXPECT(F.SetTime(c, t) == 0, "%s SetTime", m->name);
            EXPECT(F.SetContinuousStates(c, x, m->nx) == 0, "%s SetContinuousStates", m->name);
            int ev = 0, term = 0;
            EXPECT(F.CompletedIntegratorStep(c, 1, &ev, &term) == 0, "%s CompletedIntegratorStep", m->name);
            EXPECT(F.GetEventIndicators(c, z, m->nz) == 0, "%s GetEventIndicators", m->name);
            if (m->directional && m->n_in && k % 8 == 0) {
                double seed = 1.0, col[64];
                EXPECT(F.GetDirectionalDerivative(c, m->out, m->n_out, m->in, 1, &seed, col) == 0,
                       "%s ME GetDirectionalDerivative", m->name);
            }
            n_steps++;
        }
        EXPECT(F.EnterEventMode(c) == 0, "%s EnterEventMode", m->name);
        EXPECT(F.NewDiscreteStates(c, &info) <= 1, "%s NewDiscreteStates", m->name);
        /* FMU state and image in event mode */
        fmi2FMUstate s = NULL, s2 = NULL;
        EXPECT(F.GetFMUstate(c, &s) == 0 && s, "%s ME GetFMUstate", m->name);
        size_t size = 0;
        EXPECT(F.SerializedFMUstateSize(c, s, &size) == 0, "size");
        char *img = malloc(size);
        EXPECT(F.SerializeFMUstate(c, s, img, size) == 0, "serialize");
        EXPECT(F.DeSerializeFMUstate(c, img, size, &s2) == 0, "deserialize");
        EXPECT(F.SetFMUstate(c, s2) == 0, "restore");
        free(img);
        EXPECT(F.FreeFMUstate(c, &s2) == 0, "free");
        n_states += 2;
        n_images++;
        if (pass == 0) {
            /* errors: a wrong size, a NaN time; then Reset */
            EXPECT(F.GetDerivatives(c, dx, m->nx + 1) == 3, "%s wrong nx", m->name);
            EXPECT(F.Reset(c) == 0, "%s ME reset", m->name);
        } else {
            EXPECT(F.Terminate(c) == 0, "%s ME terminate", m->name);
        }
        (void)s; /* freed by FreeInstance */
    }
    F.FreeInstance(c);
    free(x);
    free(dx);
    free(z);
}

static void *lookup(void *lib, const char *name) { return dlsym(lib, name); }

int main(int argc, char **argv) {
    if (argc < 5) {
        fprintf(stderr, "usage: %s <lib.so> <rounds> <steps> <modelDescription.xml>...\n", argv[0]);
        return 2;
    }
    void *lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        fprintf(stderr, "dlopen: %s\n", dlerror());
        return 2;
    }
    if (fmi2_host_load(&F, lookup, lib, stderr)) return 2;
    int rounds = atoi(argv[2]), steps = atoi(argv[3]);
    for (int i = 4; i < argc; i++) {
        Model m;
        if (!load_model(argv[i], &m)) {
            fprintf(stderr, "%s: no GUID found\n", argv[i]);
            return 2;
        }
        for (int r = 0; r < rounds; r++) {
            one_round(&m, steps);
            me_round(&m, steps / 4);
        }
        printf("%-16s %zu inputs %zu outputs, %zu states %zu event indicators, %d rounds of %d steps\n",
               m.name, m.n_in, m.n_out, m.nx, m.nz, rounds, steps);
    }
    /* The library is not unloaded: its variable tables (one OnceLock per model, built on
     * first use, ~1.2 MB in all with the Model Exchange rows) are never freed, so dlclose would turn them into "definitely
     * lost" memory (once per load/unload cycle; see HARNESS_DLCLOSE). */
    if (getenv("HARNESS_DLCLOSE")) dlclose(lib);
    printf("instances %ld, steps %ld, FMU states %ld, images %ld, messages %ld (errors %ld), failures %ld\n",
           n_instances, n_steps, n_states, n_images, n_messages, n_errors_logged, n_failures);
    return n_failures ? 1 : 0;
}
