/* FMI 3.0 for the C bench harnesses (benches/ffi3_harness.c, benches/me3_harness.c): the few
 * types and function pointer types of the standard (FMI 3.0.2, fmi3PlatformTypes.h and
 * fmi3FunctionTypes.h, written out here; signatures as src/fmi3/exports.rs exports them), one
 * struct with a pointer to each function the harnesses call, and its loader (dlsym). */
#ifndef SERVO_FMU_FMI3_BENCH_H
#define SERVO_FMU_FMI3_BENCH_H

#include <dlfcn.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

/* ---- fmi3PlatformTypes.h ---------------------------------------------------------------- */
typedef void *fmi3Instance;
typedef void *fmi3InstanceEnvironment;
typedef uint32_t fmi3ValueReference;
typedef double fmi3Float64;
typedef bool fmi3Boolean;
typedef const char *fmi3String;

/* ---- fmi3FunctionTypes.h ---------------------------------------------------------------- */
typedef enum { fmi3OK, fmi3Warning, fmi3Discard, fmi3Error, fmi3Fatal } fmi3Status;

typedef void (*fmi3LogMessageCallback)(fmi3InstanceEnvironment, fmi3Status, fmi3String,
                                       fmi3String);
typedef void (*fmi3IntermediateUpdateCallback)(fmi3InstanceEnvironment, fmi3Float64, fmi3Boolean,
                                               fmi3Boolean, fmi3Boolean, fmi3Boolean,
                                               fmi3Boolean *, fmi3Float64 *);

typedef struct {
    fmi3Instance (*InstantiateCoSimulation)(fmi3String, fmi3String, fmi3String, fmi3Boolean,
                                            fmi3Boolean, fmi3Boolean, fmi3Boolean,
                                            const fmi3ValueReference[], size_t,
                                            fmi3InstanceEnvironment, fmi3LogMessageCallback,
                                            fmi3IntermediateUpdateCallback);
    fmi3Instance (*InstantiateModelExchange)(fmi3String, fmi3String, fmi3String, fmi3Boolean,
                                             fmi3Boolean, fmi3InstanceEnvironment,
                                             fmi3LogMessageCallback);
    void (*FreeInstance)(fmi3Instance);
    fmi3Status (*EnterInitializationMode)(fmi3Instance, fmi3Boolean, fmi3Float64, fmi3Float64,
                                          fmi3Boolean, fmi3Float64);
    fmi3Status (*ExitInitializationMode)(fmi3Instance);
    fmi3Status (*Terminate)(fmi3Instance);
    fmi3Status (*SetBoolean)(fmi3Instance, const fmi3ValueReference[], size_t,
                             const fmi3Boolean[], size_t);
    fmi3Status (*GetFloat64)(fmi3Instance, const fmi3ValueReference[], size_t, fmi3Float64[],
                             size_t);
    fmi3Status (*DoStep)(fmi3Instance, fmi3Float64, fmi3Float64, fmi3Boolean, fmi3Boolean *,
                         fmi3Boolean *, fmi3Boolean *, fmi3Float64 *);
    fmi3Status (*UpdateDiscreteStates)(fmi3Instance, fmi3Boolean *, fmi3Boolean *,
                                       fmi3Boolean *, fmi3Boolean *, fmi3Boolean *,
                                       fmi3Float64 *);
    fmi3Status (*EnterContinuousTimeMode)(fmi3Instance);
    fmi3Status (*SetTime)(fmi3Instance, fmi3Float64);
    fmi3Status (*SetContinuousStates)(fmi3Instance, const fmi3Float64[], size_t);
    fmi3Status (*GetContinuousStateDerivatives)(fmi3Instance, fmi3Float64[], size_t);
    fmi3Status (*GetEventIndicators)(fmi3Instance, fmi3Float64[], size_t);
    fmi3Status (*GetContinuousStates)(fmi3Instance, fmi3Float64[], size_t);
    fmi3Status (*GetNumberOfContinuousStates)(fmi3Instance, size_t *);
    fmi3Status (*GetNumberOfEventIndicators)(fmi3Instance, size_t *);
    fmi3Status (*GetDirectionalDerivative)(fmi3Instance, const fmi3ValueReference[], size_t,
                                           const fmi3ValueReference[], size_t,
                                           const fmi3Float64[], size_t, fmi3Float64[], size_t);
} Fmi3Functions;

/* The members, X(member) for fmi3member. */
#define FMI3_BENCH_FUNCTIONS(X)                                                                 \
    X(InstantiateCoSimulation) X(InstantiateModelExchange) X(FreeInstance)                      \
    X(EnterInitializationMode) X(ExitInitializationMode) X(Terminate) X(SetBoolean)             \
    X(GetFloat64) X(DoStep) X(UpdateDiscreteStates) X(EnterContinuousTimeMode) X(SetTime)       \
    X(SetContinuousStates) X(GetContinuousStateDerivatives) X(GetEventIndicators)               \
    X(GetContinuousStates) X(GetNumberOfContinuousStates) X(GetNumberOfEventIndicators)         \
    X(GetDirectionalDerivative)

/* Fills `f` from `lib` (a dlopen handle); the number of symbols missing (named on stderr). */
static size_t fmi3_bench_load(Fmi3Functions *f, void *lib) {
    size_t missing = 0;
#define FMI3_BENCH_LOAD_(member)                                                                \
    {                                                                                           \
        *(void **)(&f->member) = dlsym(lib, "fmi3" #member);                                    \
        if (!f->member) {                                                                       \
            missing++;                                                                          \
            fprintf(stderr, "missing symbol fmi3" #member "\n");                                \
        }                                                                                       \
    }
    FMI3_BENCH_FUNCTIONS(FMI3_BENCH_LOAD_)
#undef FMI3_BENCH_LOAD_
    return missing;
}

#endif
