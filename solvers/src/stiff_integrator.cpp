#include "solvers/stiff_integrator.hpp"

#include "sundials_handles.hpp"

#include "dense_lu_linear_solver.hpp"

#include <cvodes/cvodes.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

namespace gp::solvers {
namespace {

using sundials::ContextPtr;
using sundials::LinearSolverPtr;
using sundials::MatrixPtr;
using sundials::VectorPtr;

struct CvodeDeleter {
  void operator()(void* mem) const { CVodeFree(&mem); }
};

using CvodePtr = std::unique_ptr<void, CvodeDeleter>;

// The serial N_Vector operations CVODES spends most of its own time in, written as plain
// loops that the compiler vectorizes: the distribution's libsundials_nvecserial (built
// without vectorization) took about 15 instructions per element of N_VLinearSum, 17 % of
// the pump's instructions for vectors of 25-50 elements. Every result is element for element
// the distribution's (a * x + b * y with its special cases a, b = +-1 gives the same
// doubles: multiplying by +-1 is exact; its a = +-b cases are kept), so the integration is
// bitwise that with the distribution's operations.
// Installed on the vectors CVODES clones its own from (N_VClone copies the operations).
void linearSum(sunrealtype a, N_Vector x, sunrealtype b, N_Vector y, N_Vector z) {
  const sunindextype n = NV_LENGTH_S(x);
  const double* xd = NV_DATA_S(x);
  const double* yd = NV_DATA_S(y);
  double* zd = NV_DATA_S(z);
  // The distribution's special cases a = b and a = -b factor the coefficient out.
  if (a == b && a != 1.0 && a != -1.0) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * (xd[i] + yd[i]);
  } else if (a == -b && a != 1.0 && a != -1.0) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * (xd[i] - yd[i]);
  } else {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * xd[i] + b * yd[i];
  }
}
void constant(sunrealtype c, N_Vector z) {
  const sunindextype n = NV_LENGTH_S(z);
  double* zd = NV_DATA_S(z);
  for (sunindextype i = 0; i < n; ++i) zd[i] = c;
}
void scale(sunrealtype c, N_Vector x, N_Vector z) {
  const sunindextype n = NV_LENGTH_S(x);
  const double* xd = NV_DATA_S(x);
  double* zd = NV_DATA_S(z);
  for (sunindextype i = 0; i < n; ++i) zd[i] = c * xd[i];
}
sunrealtype weightedSquareSum(N_Vector x, N_Vector w) {
  const sunindextype n = NV_LENGTH_S(x);
  const double* xd = NV_DATA_S(x);
  const double* wd = NV_DATA_S(w);
  double sum = 0.0;  // in the distribution's order
  for (sunindextype i = 0; i < n; ++i) {
    const double v = xd[i] * wd[i];
    sum += v * v;
  }
  return sum;
}
sunrealtype weightedRmsNorm(N_Vector x, N_Vector w) {
  return std::sqrt(weightedSquareSum(x, w) / static_cast<double>(NV_LENGTH_S(x)));
}
void installVectorOperations(N_Vector v) {
  v->ops->nvlinearsum = linearSum;
  v->ops->nvconst = constant;
  v->ops->nvscale = scale;
  v->ops->nvwsqrsumlocal = weightedSquareSum;
  v->ops->nvwrmsnorm = weightedRmsNorm;
}

}  // namespace

struct StiffIntegrator::Impl {
  std::size_t n;
  std::size_t nq;
  RightHandSide rhs;
  JacobianFunction jacobianFunction;
  IntegratorOptions options;
  ContextPtr context;
  VectorPtr y;
  VectorPtr q;
  VectorPtr qShifted;  // scratch of setQuadratures
  VectorPtr absTol;
  MatrixPtr jacobian;
  DenseLuFactorisation factorisation;  // declared before linearSolver, which refers to it
  std::vector<double> savedJacobian;   // the model's last Jacobian (column-major), reused while CVODES allows
  bool haveSavedJacobian = false;
  long jacobianEvaluations = 0;
  LinearSolverPtr linearSolver;
  CvodePtr cvode;
  double t = 0.0;
  bool stopTimeSet = false;  // a stop time of an exact stop is set in CVODES
  std::string lastError;
  // The last exception of a model callback: CVODES' own message, which replaces lastError
  // when it gives up, does not name the cause, so the failure quotes both.
  std::string callbackError;
  IntegratorStatistics beforeRestarts;  // counts of the CVODES runs before the last restart

  static int stateRhs(sunrealtype time, N_Vector yv, N_Vector ydot, void* data) {
    auto* self = static_cast<Impl*>(data);
    return self->evaluate(time, yv, N_VGetArrayPointer(ydot), self->n, nullptr, 0);
  }
  static int quadratureRhs(sunrealtype time, N_Vector yv, N_Vector qdot, void* data) {
    auto* self = static_cast<Impl*>(data);
    return self->evaluate(time, yv, nullptr, 0, N_VGetArrayPointer(qdot), self->nq);
  }
  int evaluate(double time, N_Vector yv, double* ydot, std::size_t ny, double* qdot, std::size_t nqd) {
    try {
      rhs(time, std::span<const double>(N_VGetArrayPointer(yv), n), std::span<double>(ydot, ny),
          std::span<double>(qdot, nqd));
      return 0;
    } catch (const std::exception& e) {
      lastError = callbackError = e.what();
      return -1;  // unrecoverable: CVODES stops and reports CV_RHSFUNC_FAIL
    }
  }
  // The Newton matrix M = I - gamma J, formed here rather than by CVODES: its generic path
  // zeroes, copies and scales the matrix through SUNDIALS' matrix operations, which took
  // 17 % of the run time for 24 unknowns. J is the model's own, kept and reused while
  // CVODES says it may (jok). With a block split the upper right block, which the
  // factorisation leaves out, is not formed.
  static int linearSystem(sunrealtype time, N_Vector yv, N_Vector, SUNMatrix a, sunbooleantype jok,
                          sunbooleantype* jcur, sunrealtype gamma, void* data, N_Vector, N_Vector, N_Vector) {
    auto* self = static_cast<Impl*>(data);
    try {
      const std::size_t n = self->n;
      if (!jok || !self->haveSavedJacobian) {
        self->savedJacobian.assign(n * n, 0.0);
        self->jacobianFunction(time, std::span<const double>(N_VGetArrayPointer(yv), n),
                               JacobianView{self->savedJacobian.data(), n});
        self->haveSavedJacobian = true;
        ++self->jacobianEvaluations;
        *jcur = SUNTRUE;
      } else {
        *jcur = SUNFALSE;
      }
      const std::size_t split =
          self->options.lowerTriangularSplit < n ? self->options.lowerTriangularSplit : 0;
      double* m = SUNDenseMatrix_Data(a);
      const double* j = self->savedJacobian.data();
      for (std::size_t c = 0; c < n; ++c) {
        // Column c: rows from split on only where c >= split (the upper right block is out).
        const std::size_t first = c >= split ? split : 0;
        double* mc = m + c * n;
        const double* jc = j + c * n;
        for (std::size_t r = first; r < n; ++r) mc[r] = -gamma * jc[r];
        mc[c] += 1.0;
      }
      return 0;
    } catch (const std::exception& e) {
      self->lastError = self->callbackError = e.what();
      return -1;
    }
  }
  static int errorWeightCallback(N_Vector yv, N_Vector ewt, void* data) {
    auto* self = static_cast<Impl*>(data);
    try {
      // CVODES sets the weights from zn[0], the solution at its current time tn.
      sunrealtype tn = self->t;
      CVodeGetCurrentTime(self->cvode.get(), &tn);
      self->options.errorWeights(tn, std::span<const double>(N_VGetArrayPointer(yv), self->n),
                                 std::span<double>(N_VGetArrayPointer(ewt), self->n));
      return 0;
    } catch (const std::exception& e) {
      self->lastError = e.what();
      return -1;
    }
  }
  static void errorHandler(int, const char* module, const char* function, char* msg, void* data) {
    // CVODES would print to stderr; an FMU must not, so keep the text for the exception.
    auto* self = static_cast<Impl*>(data);
    self->lastError = std::string(module) + "/" + function + ": " + msg;
    if (!self->callbackError.empty()) self->lastError += " (model: " + self->callbackError + ")";
  }
  void check(int flag, const char* what) const {
    if (flag < 0) throw IntegrationFailure(std::string(what) + " failed (" + std::to_string(flag) + ")");
  }
  // The counters of the current CVODES run (since its last (re)initialisation).
  IntegratorStatistics currentRun() const {
    IntegratorStatistics st;
    void* mem = cvode.get();
    CVodeGetNumSteps(mem, &st.steps);
    CVodeGetNumRhsEvals(mem, &st.rhsEvaluations);
    CVodeGetNumJacEvals(mem, &st.jacobianEvaluations);
    CVodeGetNumNonlinSolvConvFails(mem, &st.nonlinearConvergenceFailures);
    CVodeGetNumErrTestFails(mem, &st.errorTestFailures);
    return st;
  }
};

StiffIntegrator::StiffIntegrator(std::size_t stateSize, std::size_t quadratureSize, RightHandSide rhs,
                                 IntegratorOptions options, JacobianFunction jacobian)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.n = stateSize;
  s.nq = quadratureSize;
  s.rhs = std::move(rhs);
  s.options = std::move(options);
  s.jacobianFunction = std::move(jacobian);
  SUNContext ctx = nullptr;
  if (SUNContext_Create(nullptr, &ctx) != 0) throw IntegrationFailure("SUNContext_Create failed");
  s.context.reset(ctx);
  const auto len = static_cast<sunindextype>(s.n);
  s.y.reset(N_VNew_Serial(len, ctx));
  s.absTol.reset(N_VNew_Serial(len, ctx));
  if (!s.y || !s.absTol) throw IntegrationFailure("N_VNew_Serial failed");
  installVectorOperations(s.y.get());
  installVectorOperations(s.absTol.get());
  N_VConst(0.0, s.y.get());
  double* tol = N_VGetArrayPointer(s.absTol.get());
  for (std::size_t i = 0; i < s.n; ++i)
    tol[i] = s.options.absoluteTolerances.empty() ? 1e-8 : s.options.absoluteTolerances.at(i);
  if (s.nq > 0) {
    s.q.reset(N_VNew_Serial(static_cast<sunindextype>(s.nq), ctx));
    if (!s.q) throw IntegrationFailure("N_VNew_Serial failed");
    installVectorOperations(s.q.get());
    N_VConst(0.0, s.q.get());
    s.qShifted.reset(N_VClone(s.q.get()));
    if (!s.qShifted) throw IntegrationFailure("N_VClone failed");
  }
  s.cvode.reset(CVodeCreate(CV_BDF, ctx));
  if (!s.cvode) throw IntegrationFailure("CVodeCreate failed");
  void* mem = s.cvode.get();
  s.check(CVodeSetErrHandlerFn(mem, &Impl::errorHandler, &s), "CVodeSetErrHandlerFn");
  s.check(CVodeInit(mem, &Impl::stateRhs, 0.0, s.y.get()), "CVodeInit");
  s.check(CVodeSetUserData(mem, &s), "CVodeSetUserData");
  if (s.options.errorWeights)
    s.check(CVodeWFtolerances(mem, &Impl::errorWeightCallback), "CVodeWFtolerances");
  else
    s.check(CVodeSVtolerances(mem, s.options.relativeTolerance, s.absTol.get()), "CVodeSVtolerances");
  s.jacobian.reset(SUNDenseMatrix(len, len, ctx));
  s.factorisation.lowerTriangularSplit = s.options.lowerTriangularSplit;
  s.linearSolver.reset(makeDenseLuLinearSolver(ctx, s.factorisation));
  if (!s.jacobian || !s.linearSolver) throw IntegrationFailure("dense linear solver allocation failed");
  // Dense direct solver (in-place LU): the systems are small (tens of control volumes). The
  // Jacobian is the model's own when it provides one, else CVODES' difference quotients.
  s.check(CVodeSetLinearSolver(mem, s.linearSolver.get(), s.jacobian.get()), "CVodeSetLinearSolver");
  if (s.jacobianFunction) s.check(CVodeSetLinSysFn(mem, &Impl::linearSystem), "CVodeSetLinSysFn");
  s.check(CVodeSetJacEvalFrequency(mem, s.options.jacobianEvaluationInterval), "CVodeSetJacEvalFrequency");
  s.check(CVodeSetLSetupFrequency(mem, s.options.linearSolverSetupInterval), "CVodeSetLSetupFrequency");
  s.check(CVodeSetMaxNumSteps(mem, s.options.maximumStepsPerCall), "CVodeSetMaxNumSteps");
  s.check(CVodeSetMaxOrd(mem, s.options.maximumOrder), "CVodeSetMaxOrd");
  if (s.options.maximumStep > 0) s.check(CVodeSetMaxStep(mem, s.options.maximumStep), "CVodeSetMaxStep");
  if (s.nq > 0) {
    s.check(CVodeQuadInit(mem, &Impl::quadratureRhs, s.q.get()), "CVodeQuadInit");
    if (s.options.quadratureAbsoluteTolerances.empty()) {
      s.check(CVodeQuadSStolerances(mem, s.options.quadratureRelativeTolerance,
                                    s.options.quadratureAbsoluteTolerance),
              "CVodeQuadSStolerances");
    } else {
      if (s.options.quadratureAbsoluteTolerances.size() != s.nq)
        throw std::invalid_argument("quadratureAbsoluteTolerances: one per quadrature");
      const VectorPtr tolerances(N_VClone(s.q.get()));
      if (!tolerances) throw IntegrationFailure("N_VClone failed");
      std::copy(s.options.quadratureAbsoluteTolerances.begin(), s.options.quadratureAbsoluteTolerances.end(),
                N_VGetArrayPointer(tolerances.get()));
      // CVODES copies the tolerances into its own vector.
      s.check(CVodeQuadSVtolerances(mem, s.options.quadratureRelativeTolerance, tolerances.get()),
              "CVodeQuadSVtolerances");
    }
    s.check(CVodeSetQuadErrCon(mem, SUNTRUE), "CVodeSetQuadErrCon");
  }
}

StiffIntegrator::~StiffIntegrator() = default;

void StiffIntegrator::restart(double t0, std::span<const double> y0, std::span<const double> q0) {
  Impl& s = *impl_;
  if (y0.size() != s.n || q0.size() != s.nq) throw std::invalid_argument("restart: wrong vector sizes");
  // CVodeReInit zeroes CVODES' counters: keep them for statistics().
  const IntegratorStatistics run = s.currentRun();
  s.beforeRestarts.steps += run.steps;
  s.beforeRestarts.rhsEvaluations += run.rhsEvaluations;
  s.beforeRestarts.nonlinearConvergenceFailures += run.nonlinearConvergenceFailures;
  s.beforeRestarts.errorTestFailures += run.errorTestFailures;
  if (!s.jacobianFunction) s.beforeRestarts.jacobianEvaluations += run.jacobianEvaluations;
  ++s.beforeRestarts.restarts;
  std::copy(y0.begin(), y0.end(), N_VGetArrayPointer(s.y.get()));
  s.check(CVodeReInit(s.cvode.get(), t0, s.y.get()), "CVodeReInit");
  s.haveSavedJacobian = false;  // a restart may follow a discontinuity
  if (s.nq > 0) {
    std::copy(q0.begin(), q0.end(), N_VGetArrayPointer(s.q.get()));
    s.check(CVodeQuadReInit(s.cvode.get(), s.q.get()), "CVodeQuadReInit");
  }
  s.t = t0;
}

void StiffIntegrator::setQuadratures(std::span<const double> q) {
  Impl& s = *impl_;
  if (q.size() != s.nq) throw std::invalid_argument("setQuadratures: wrong vector size");
  if (s.nq == 0) return;
  void* mem = s.cvode.get();
  // CVODES' own time tn is time() after a restart or an exact stop, and may lie beyond it
  // after an interpolating advanceTo (or a stop reached within rounding): its value at tn
  // then moves by what the value at time() moves.
  sunrealtype tn = s.t;
  CVodeGetCurrentTime(mem, &tn);
  double* now = N_VGetArrayPointer(s.q.get());  // the quadratures at time()
  double* shifted = N_VGetArrayPointer(s.qShifted.get());
  if (tn == s.t) {
    std::copy(q.begin(), q.end(), shifted);
  } else {
    s.check(CVodeGetQuadDky(mem, tn, 0, s.qShifted.get()), "CVodeGetQuadDky");
    for (std::size_t i = 0; i < s.nq; ++i) shifted[i] += q[i] - now[i];
  }
  // CVodeQuadReInit sets the value in the history (znQ[0]) and the quadratures' counters only.
  s.check(CVodeQuadReInit(mem, s.qShifted.get()), "CVodeQuadReInit");
  std::copy(q.begin(), q.end(), now);
}

bool StiffIntegrator::exactStopsByDefault() const { return impl_->options.exactStops; }

void StiffIntegrator::advanceTo(double tEnd, bool exactStop) {
  Impl& s = *impl_;
  if (!(tEnd > s.t)) return;
  s.lastError.clear();
  s.callbackError.clear();
  void* mem = s.cvode.get();
  // An earlier interpolating call may have stepped past tEnd already: then tEnd can only
  // be interpolated (a stop time behind CVODES' time is an error).
  sunrealtype tn = s.t;
  if (exactStop) CVodeGetCurrentTime(mem, &tn);
  if (exactStop && !(tn > tEnd)) {
    s.check(CVodeSetStopTime(mem, tEnd), "CVodeSetStopTime");
    s.stopTimeSet = true;
  } else if (s.stopTimeSet) {
    // SUNDIALS 6.4 has no CVodeClearStopTime: a stop time beyond any reach does the same.
    s.check(CVodeSetStopTime(mem, std::numeric_limits<double>::max()), "CVodeSetStopTime");
    s.stopTimeSet = false;
  }
  // Without a stop time CVode steps until its own time tn reaches or passes tEnd (none at
  // all when an earlier call already stepped past it) and interpolates y there.
  sunrealtype reached = s.t;
  for (;;) {
    const sunrealtype before = reached;
    const int flag = CVode(mem, tEnd, s.y.get(), &reached, CV_NORMAL);
    if (flag >= 0) break;
    // CV_TOO_MUCH_WORK only says that maximumStepsPerCall steps did not reach tEnd; CVODES
    // continues where it stopped when called again (its documented use), so a long
    // interval is integrated in pieces. No progress in a whole call is a real failure.
    if (flag == CV_TOO_MUCH_WORK && reached > before) continue;
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", reached);
    throw IntegrationFailure("CVODES failed at t = " + std::string(text) + " s (flag " + std::to_string(flag) +
                             (flag == CV_TOO_MUCH_WORK ? ", no progress in " + std::to_string(s.options.maximumStepsPerCall) +
                                                             " steps"
                                                       : std::string()) +
                             "): " + s.lastError);
  }
  s.t = tEnd;  // CV_TSTOP_RETURN or an interpolation at tEnd: reached == tEnd exactly
  if (s.nq > 0) {
    sunrealtype tq = 0;
    s.check(CVodeGetQuad(mem, &tq, s.q.get()), "CVodeGetQuad");
  }
}

double StiffIntegrator::time() const { return impl_->t; }

std::span<const double> StiffIntegrator::state() const {
  return {N_VGetArrayPointer(impl_->y.get()), impl_->n};
}

std::span<const double> StiffIntegrator::quadratures() const {
  if (impl_->nq == 0) return {};
  return {N_VGetArrayPointer(impl_->q.get()), impl_->nq};
}

IntegratorStatistics StiffIntegrator::statistics() const {
  const Impl& s = *impl_;
  IntegratorStatistics st = s.currentRun();
  const IntegratorStatistics& b = s.beforeRestarts;
  st.steps += b.steps;
  st.rhsEvaluations += b.rhsEvaluations;
  st.nonlinearConvergenceFailures += b.nonlinearConvergenceFailures;
  st.errorTestFailures += b.errorTestFailures;
  // The model's own Jacobian is counted here across restarts; CVODES counts its own.
  st.jacobianEvaluations = s.jacobianFunction ? s.jacobianEvaluations : st.jacobianEvaluations + b.jacobianEvaluations;
  st.restarts = b.restarts;
  return st;
}

}  // namespace gp::solvers

namespace gp::solvers {

double StiffIntegrator::lastStepSize() const {
  sunrealtype h = 0;
  CVodeGetLastStep(impl_->cvode.get(), &h);
  return h;
}

int StiffIntegrator::lastOrder() const {
  int q = 0;
  CVodeGetLastOrder(impl_->cvode.get(), &q);
  return q;
}

std::vector<double> StiffIntegrator::weightedLocalErrors() const {
  const Impl& s = *impl_;
  VectorPtr errors(N_VClone(s.y.get()));
  VectorPtr weights(N_VClone(s.y.get()));
  CVodeGetEstLocalErrors(s.cvode.get(), errors.get());
  CVodeGetErrWeights(s.cvode.get(), weights.get());
  std::vector<double> out(s.n);
  for (std::size_t i = 0; i < s.n; ++i)
    out[i] = std::abs(N_VGetArrayPointer(errors.get())[i] * N_VGetArrayPointer(weights.get())[i]);
  return out;
}

}  // namespace gp::solvers
