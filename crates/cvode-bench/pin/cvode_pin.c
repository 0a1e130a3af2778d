/* The signatures crates/cvode-bench/src/sundials.rs gives the CVODE functions it opens,
   written here in C one line per field in the same order, checked against the installed
   SUNDIALS headers: compiling this file fails if any differs (gcc/clang builtin type
   comparison, not a warning). scripts/cvode-bench.sh compiles it (-fsyntax-only). */
#include <stdint.h>
#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#define SAME(a, b) __builtin_types_compatible_p(a, b)
#define PIN(fn, type) _Static_assert(SAME(__typeof__(&fn), type), #fn " differs from sundials.rs")

/* Real = f64, Index = i64 */
_Static_assert(SAME(sunrealtype, double), "sunrealtype is not double");
_Static_assert(SAME(sunindextype, int64_t), "sunindextype is not int64_t");
_Static_assert(CV_BDF == 2 && CV_NORMAL == 1, "CV_BDF, CV_NORMAL");
_Static_assert(CV_SUCCESS == 0 && CV_TSTOP_RETURN == 1, "CV_SUCCESS, CV_TSTOP_RETURN");

typedef int (*rhs_t)(double, N_Vector, N_Vector, void *);
typedef int (*jac_t)(double, N_Vector, N_Vector, SUNMatrix, void *, N_Vector, N_Vector, N_Vector);
_Static_assert(SAME(rhs_t, CVRhsFn), "RhsFn");
_Static_assert(SAME(jac_t, CVLsJacFn), "JacFn");

PIN(SUNContext_Create, int (*)(void *, SUNContext *));
PIN(SUNContext_Free, int (*)(SUNContext *));
PIN(N_VNew_Serial, N_Vector (*)(int64_t, SUNContext));
PIN(N_VGetArrayPointer, double *(*)(N_Vector));
PIN(N_VDestroy, void (*)(N_Vector));
PIN(SUNDenseMatrix, SUNMatrix (*)(int64_t, int64_t, SUNContext));
PIN(SUNDenseMatrix_Data, double *(*)(SUNMatrix));
PIN(SUNMatDestroy, void (*)(SUNMatrix));
PIN(SUNLinSol_Dense, SUNLinearSolver (*)(N_Vector, SUNMatrix, SUNContext));
PIN(SUNLinSolFree, int (*)(SUNLinearSolver));
PIN(CVodeCreate, void *(*)(int, SUNContext));
PIN(CVodeInit, int (*)(void *, rhs_t, double, N_Vector));
PIN(CVodeReInit, int (*)(void *, double, N_Vector));
PIN(CVodeSVtolerances, int (*)(void *, double, N_Vector));
PIN(CVodeSetUserData, int (*)(void *, void *));
PIN(CVodeSetMaxNumSteps, int (*)(void *, long));
PIN(CVodeSetMaxOrd, int (*)(void *, int));
PIN(CVodeSetStopTime, int (*)(void *, double));
PIN(CVodeSetLinearSolver, int (*)(void *, SUNLinearSolver, SUNMatrix));
PIN(CVodeSetJacFn, int (*)(void *, jac_t));
PIN(CVode, int (*)(void *, double, N_Vector, double *, int));
PIN(CVodeGetNumSteps, int (*)(void *, long *));
PIN(CVodeGetNumRhsEvals, int (*)(void *, long *));
PIN(CVodeGetNumLinRhsEvals, int (*)(void *, long *));
PIN(CVodeGetNumJacEvals, int (*)(void *, long *));
PIN(CVodeGetNumErrTestFails, int (*)(void *, long *));
PIN(CVodeFree, void (*)(void **));
