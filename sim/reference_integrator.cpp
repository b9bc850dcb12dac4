// Reference integrator: CVODE BDF (dense direct linear solver, difference-quotient Jacobian) at a
// tight relative tolerance, never stepping past the tick (CVodeSetStopTime) and re-initialised
// whenever the right-hand side jumps (CVodeReInit). Slow by design: it is what the fast
// integrator is checked against, not what closed-loop runs use.
#include <cvode/cvode.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/plant_integrator.hpp"
#include "sim/sundials_support.hpp"

namespace gondola::sim {
namespace {

// A forward-difference Jacobian in the solver's work vectors: CVODE's own difference-quotient
// Jacobian clones an N_Vector wrapper (malloc) at every evaluation.
int difference_jacobian(double t, N_Vector y, N_Vector fy, SUNMatrix jac, void* user_data, N_Vector perturbed,
                        N_Vector f_perturbed, N_Vector /*tmp3*/) {
  const double* y0 = N_VGetArrayPointer(y);
  const double* f0 = N_VGetArrayPointer(fy);
  double* yp = N_VGetArrayPointer(perturbed);
  const double* fp = N_VGetArrayPointer(f_perturbed);
  N_VScale(1.0, y, perturbed);
  for (int j = 0; j < kStateSize; ++j) {
    const double delta = 1.5e-8 * std::fmax(std::fabs(y0[j]), 1e-3);
    yp[j] = y0[j] + delta;
    detail::model_rhs(t, perturbed, f_perturbed, user_data);
    double* column = SUNDenseMatrix_Column(jac, j);
    for (int i = 0; i < kStateSize; ++i) column[i] = (fp[i] - f0[i]) / delta;
    yp[j] = y0[j];
  }
  return 0;
}

class ReferenceIntegrator final : public PlantIntegrator {
 public:
  ReferenceIntegrator(const PlantModel& model, double rtol) {
    y_ = N_VNew_Serial(kStateSize, context_.ctx);
    abstol_ = N_VNew_Serial(kStateSize, context_.ctx);
    if (!y_ || !abstol_) throw std::runtime_error("reference integrator: N_VNew_Serial failed");
    N_VConst(0.0, y_);
    // Absolute tolerances in the states' own units: ~1e-12 rad, rad/s, m (far below any sensor).
    double* atol = N_VGetArrayPointer(abstol_);
    for (int i = 0; i < kStateSize; ++i) atol[i] = 1e-12;
    mem_ = CVodeCreate(CV_BDF, context_.ctx);
    if (!mem_) throw std::runtime_error("reference integrator: CVodeCreate failed");
    check(CVodeInit(mem_, detail::model_rhs, 0.0, y_), "CVodeInit");
    check(CVodeSVtolerances(mem_, rtol, abstol_), "CVodeSVtolerances");
    callbacks_.model = &model;
    check(CVodeSetUserData(mem_, &callbacks_), "CVodeSetUserData");
    check(CVodeSetErrHandlerFn(mem_, detail::record_error, &error_), "CVodeSetErrHandlerFn");
    matrix_ = SUNDenseMatrix(kStateSize, kStateSize, context_.ctx);
    solver_ = SUNLinSol_Dense(y_, matrix_, context_.ctx);
    if (!matrix_ || !solver_) throw std::runtime_error("reference integrator: dense matrix/solver failed");
    check(CVodeSetLinearSolver(mem_, solver_, matrix_), "CVodeSetLinearSolver");
    check(CVodeSetJacFn(mem_, difference_jacobian), "CVodeSetJacFn");
    check(CVodeSetMaxNumSteps(mem_, 100000), "CVodeSetMaxNumSteps");
    check(CVodeRootInit(mem_, kRootCount, detail::model_roots), "CVodeRootInit");
    check(CVodeSetNoInactiveRootWarn(mem_), "CVodeSetNoInactiveRootWarn");
  }

  ~ReferenceIntegrator() override {
    CVodeFree(&mem_);
    SUNLinSolFree(solver_);
    SUNMatDestroy(matrix_);
    N_VDestroy(abstol_);
    N_VDestroy(y_);
  }

  void restart(double t_s, const StateVector& y, Discontinuity) override {  // BDF's history is gone either way
    detail::copy_in(y, y_);
    CVodeReInit(mem_, t_s, y_);
  }

  Advance advance(double t_end_s, double& t_s, StateVector& y) override {
    CVodeSetStopTime(mem_, t_end_s);
    double t_reached = t_s;
    long steps_before = 0, steps_after = 0;
    CVodeGetNumSteps(mem_, &steps_before);
    const int flag = CVode(mem_, t_end_s, y_, &t_reached, CV_NORMAL);
    CVodeGetNumSteps(mem_, &steps_after);
    steps_ += steps_after - steps_before;
    detail::copy_out(y_, y);
    t_s = t_reached;
    if (flag == CV_ROOT_RETURN) return Advance::root;
    if (flag < 0) return Advance::failed;
    t_s = t_end_s;
    return Advance::reached;
  }

  void prepare(const StateVector&) override {}  // the reference runs on simulated time only

  IntegratorStats stats() const override {
    return IntegratorStats{steps_, callbacks_.rhs_evaluations, callbacks_.root_evaluations};
  }

  const char* last_error() const override { return error_.text.data(); }

 private:
  void check(int flag, const char* what) {
    if (flag != 0) throw std::runtime_error(std::string("reference integrator: ") + what + " failed");
  }

  detail::SundialsContext context_;
  detail::ErrorText error_;
  detail::Callbacks callbacks_;
  long steps_ = 0;
  N_Vector y_ = nullptr;
  N_Vector abstol_ = nullptr;
  SUNMatrix matrix_ = nullptr;
  SUNLinearSolver solver_ = nullptr;
  void* mem_ = nullptr;
};

}  // namespace

std::unique_ptr<PlantIntegrator> make_reference_integrator(const PlantModel& model, double rtol) {
  return std::make_unique<ReferenceIntegrator>(model, rtol);
}

}  // namespace gondola::sim
