/* FMI 2.0 for C hosts of servo-fmu: the types of the standard (FMI 2.0.x, fmi2TypesPlatform.h
 * and fmi2FunctionTypes.h, written out here), one struct with a pointer to each of the 44
 * functions of the Co-Simulation and Model Exchange interfaces (standard signatures), the table
 * of their names, and one loader that fills the struct through a symbol lookup of the host
 * (dlsym, GetProcAddress), and a reader for the model description. Included by tools/memcheck/harness.c, tests/cross/harness.c,
 * benches/ffi_harness.c and benches/me_harness.c (relative include, no -I needed). */
#ifndef SERVO_FMU_FMI2_HOST_H
#define SERVO_FMU_FMI2_HOST_H

#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>

/* ---- fmi2TypesPlatform.h ---------------------------------------------------------------- */
typedef void *fmi2Component;
typedef void *fmi2ComponentEnvironment;
typedef void *fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef char fmi2Char;
typedef const fmi2Char *fmi2String;
typedef char fmi2Byte;
#define fmi2True 1
#define fmi2False 0

/* ---- fmi2FunctionTypes.h ---------------------------------------------------------------- */
typedef enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending } fmi2Status;
typedef enum { fmi2ModelExchange, fmi2CoSimulation } fmi2Type;
typedef enum {
    fmi2DoStepStatus,
    fmi2PendingStatus,
    fmi2LastSuccessfulTime,
    fmi2Terminated
} fmi2StatusKind;

typedef void (*fmi2CallbackLogger)(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String,
                                   fmi2String, ...);
typedef void *(*fmi2CallbackAllocateMemory)(size_t, size_t);
typedef void (*fmi2CallbackFreeMemory)(void *);
typedef void (*fmi2StepFinished)(fmi2ComponentEnvironment, fmi2Status);

typedef struct {
    const fmi2CallbackLogger logger;
    const fmi2CallbackAllocateMemory allocateMemory;
    const fmi2CallbackFreeMemory freeMemory;
    const fmi2StepFinished stepFinished;
    const fmi2ComponentEnvironment componentEnvironment;
} fmi2CallbackFunctions;

typedef struct {
    fmi2Boolean newDiscreteStatesNeeded;
    fmi2Boolean terminateSimulation;
    fmi2Boolean nominalsOfContinuousStatesChanged;
    fmi2Boolean valuesOfContinuousStatesChanged;
    fmi2Boolean nextEventTimeDefined;
    fmi2Real nextEventTime;
} fmi2EventInfo;

/* ---- the 44 functions, member `X` for fmi2X ------------------------------------------------ */
typedef struct {
    /* common (section 2.1) */
    const char *(*GetTypesPlatform)(void);
    const char *(*GetVersion)(void);
    fmi2Status (*SetDebugLogging)(fmi2Component, fmi2Boolean, size_t, const fmi2String[]);
    fmi2Component (*Instantiate)(fmi2String, fmi2Type, fmi2String, fmi2String,
                                 const fmi2CallbackFunctions *, fmi2Boolean, fmi2Boolean);
    void (*FreeInstance)(fmi2Component);
    fmi2Status (*SetupExperiment)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean,
                                  fmi2Real);
    fmi2Status (*EnterInitializationMode)(fmi2Component);
    fmi2Status (*ExitInitializationMode)(fmi2Component);
    fmi2Status (*Terminate)(fmi2Component);
    fmi2Status (*Reset)(fmi2Component);
    fmi2Status (*GetReal)(fmi2Component, const fmi2ValueReference[], size_t, fmi2Real[]);
    fmi2Status (*GetInteger)(fmi2Component, const fmi2ValueReference[], size_t, fmi2Integer[]);
    fmi2Status (*GetBoolean)(fmi2Component, const fmi2ValueReference[], size_t, fmi2Boolean[]);
    fmi2Status (*GetString)(fmi2Component, const fmi2ValueReference[], size_t, fmi2String[]);
    fmi2Status (*SetReal)(fmi2Component, const fmi2ValueReference[], size_t, const fmi2Real[]);
    fmi2Status (*SetInteger)(fmi2Component, const fmi2ValueReference[], size_t,
                             const fmi2Integer[]);
    fmi2Status (*SetBoolean)(fmi2Component, const fmi2ValueReference[], size_t,
                             const fmi2Boolean[]);
    fmi2Status (*SetString)(fmi2Component, const fmi2ValueReference[], size_t, const fmi2String[]);
    fmi2Status (*GetFMUstate)(fmi2Component, fmi2FMUstate *);
    fmi2Status (*SetFMUstate)(fmi2Component, fmi2FMUstate);
    fmi2Status (*FreeFMUstate)(fmi2Component, fmi2FMUstate *);
    fmi2Status (*SerializedFMUstateSize)(fmi2Component, fmi2FMUstate, size_t *);
    fmi2Status (*SerializeFMUstate)(fmi2Component, fmi2FMUstate, fmi2Byte[], size_t);
    fmi2Status (*DeSerializeFMUstate)(fmi2Component, const fmi2Byte[], size_t, fmi2FMUstate *);
    fmi2Status (*GetDirectionalDerivative)(fmi2Component, const fmi2ValueReference[], size_t,
                                           const fmi2ValueReference[], size_t, const fmi2Real[],
                                           fmi2Real[]);
    /* Co-Simulation (section 4.2) */
    fmi2Status (*SetRealInputDerivatives)(fmi2Component, const fmi2ValueReference[], size_t,
                                          const fmi2Integer[], const fmi2Real[]);
    fmi2Status (*GetRealOutputDerivatives)(fmi2Component, const fmi2ValueReference[], size_t,
                                           const fmi2Integer[], fmi2Real[]);
    fmi2Status (*DoStep)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);
    fmi2Status (*CancelStep)(fmi2Component);
    fmi2Status (*GetStatus)(fmi2Component, const fmi2StatusKind, fmi2Status *);
    fmi2Status (*GetRealStatus)(fmi2Component, const fmi2StatusKind, fmi2Real *);
    fmi2Status (*GetIntegerStatus)(fmi2Component, const fmi2StatusKind, fmi2Integer *);
    fmi2Status (*GetBooleanStatus)(fmi2Component, const fmi2StatusKind, fmi2Boolean *);
    fmi2Status (*GetStringStatus)(fmi2Component, const fmi2StatusKind, fmi2String *);
    /* Model Exchange (section 3.2) */
    fmi2Status (*EnterEventMode)(fmi2Component);
    fmi2Status (*NewDiscreteStates)(fmi2Component, fmi2EventInfo *);
    fmi2Status (*EnterContinuousTimeMode)(fmi2Component);
    fmi2Status (*CompletedIntegratorStep)(fmi2Component, fmi2Boolean, fmi2Boolean *,
                                          fmi2Boolean *);
    fmi2Status (*SetTime)(fmi2Component, fmi2Real);
    fmi2Status (*SetContinuousStates)(fmi2Component, const fmi2Real[], size_t);
    fmi2Status (*GetDerivatives)(fmi2Component, fmi2Real[], size_t);
    fmi2Status (*GetEventIndicators)(fmi2Component, fmi2Real[], size_t);
    fmi2Status (*GetContinuousStates)(fmi2Component, fmi2Real[], size_t);
    fmi2Status (*GetNominalsOfContinuousStates)(fmi2Component, fmi2Real[], size_t);
} Fmi2Functions;

/* X-list of the members above, in the same order. */
#define FMI2_HOST_FUNCTIONS(X)                                                                  \
    X(GetTypesPlatform) X(GetVersion) X(SetDebugLogging) X(Instantiate) X(FreeInstance)         \
    X(SetupExperiment) X(EnterInitializationMode) X(ExitInitializationMode) X(Terminate)        \
    X(Reset) X(GetReal) X(GetInteger) X(GetBoolean) X(GetString) X(SetReal) X(SetInteger)       \
    X(SetBoolean) X(SetString) X(GetFMUstate) X(SetFMUstate) X(FreeFMUstate)                    \
    X(SerializedFMUstateSize) X(SerializeFMUstate) X(DeSerializeFMUstate)                       \
    X(GetDirectionalDerivative) X(SetRealInputDerivatives) X(GetRealOutputDerivatives)          \
    X(DoStep) X(CancelStep) X(GetStatus) X(GetRealStatus) X(GetIntegerStatus)                   \
    X(GetBooleanStatus) X(GetStringStatus) X(EnterEventMode) X(NewDiscreteStates)               \
    X(EnterContinuousTimeMode) X(CompletedIntegratorStep) X(SetTime) X(SetContinuousStates)     \
    X(GetDerivatives) X(GetEventIndicators) X(GetContinuousStates)                              \
    X(GetNominalsOfContinuousStates)

/* "fmi2GetTypesPlatform", ... : every exported name an FMU serving both interfaces has. */
#define FMI2_HOST_NAME_(member) "fmi2" #member,
static const char *const FMI2_FUNCTION_NAMES[] = {FMI2_HOST_FUNCTIONS(FMI2_HOST_NAME_)};
#undef FMI2_HOST_NAME_
#define FMI2_N_FUNCTIONS (sizeof FMI2_FUNCTION_NAMES / sizeof FMI2_FUNCTION_NAMES[0])

/* Symbol lookup of the host: `lib` is its library handle, the result NULL if absent. */
typedef void *(*Fmi2Lookup)(void *lib, const char *name);

/* Fills every member of *f with lookup(lib, "fmi2<member>"); for each name not found prints
 * "missing symbol <name>" to `report` (unless NULL) and leaves the member NULL. Returns the
 * number of missing names (0: all 44 present). */
static size_t fmi2_host_load(Fmi2Functions *f, Fmi2Lookup lookup, void *lib, FILE *report) {
    size_t missing = 0;
#define FMI2_HOST_LOAD_(member)                                                                 \
    {                                                                                           \
        *(void **)(&f->member) = lookup(lib, "fmi2" #member);                                   \
        if (!f->member) {                                                                       \
            missing++;                                                                          \
            if (report) fprintf(report, "missing symbol fmi2" #member "\n");                    \
        }                                                                                       \
    }
    FMI2_HOST_FUNCTIONS(FMI2_HOST_LOAD_)
#undef FMI2_HOST_LOAD_
    return missing;
}

/* The whole file at `path` as a NUL-terminated string (malloc'ed; NULL if it cannot be opened,
 * empty if it cannot be read), e.g. a modelDescription.xml. */
static inline char *fmi2_host_read_text(const char *path) {
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *buf = malloc((size_t)n + 1);
    if (!buf || fread(buf, 1, (size_t)n, f) != (size_t)n) n = 0;
    if (buf) buf[n] = 0;
    fclose(f);
    return buf;
}

#endif
