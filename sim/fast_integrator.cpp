// Fast integrator: ARKODE ERKStep with the classical 4-stage RK4 tableau at a fixed step,
// (interval)/substeps per tick, landing exactly on the tick through the stop time.
//  - No error test: with a fixed step the zero-order-held inputs may jump at every tick.
//  - restart() is ERKStepReset: after a jump, the first stage must see the new inputs (without
//    it, ERKStep reuses f(t_n) from the end of the previous step, evaluated with the old ones).
//  - Root-finding on the model's two contact functions (ERKStepRootInit).
#include <arkode/arkode_erkstep.h>

#include <stdexcept>
#include <string>

#include "sim/plant_integrator.hpp"
#include "sim/sundials_support.hpp"

namespace gondola::sim {
namespace {

class FastIntegrator final : public PlantIntegrator {
 public:
  FastIntegrator(const PlantModel& model, int substeps) : substeps_(substeps < 1 ? 1 : substeps) {
    y_ = N_VNew_Serial(kStateSize, context_.ctx);
    if (!y_) throw std::runtime_error("fast integrator: N_VNew_Serial failed");
    N_VConst(0.0, y_);
    mem_ = ERKStepCreate(detail::model_rhs, 0.0, y_, context_.ctx);
    if (!mem_) throw std::runtime_error("fast integrator: ERKStepCreate failed");
    const double c[4] = {0.0, 0.5, 0.5, 1.0};
    const double a[16] = {0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0};
    const double b[4] = {1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0};
    table_ = ARKodeButcherTable_Create(4, 4, 0, const_cast<double*>(c), const_cast<double*>(a),
                                       const_cast<double*>(b), nullptr);
    check(table_ ? 0 : -1, "ARKodeButcherTable_Create");
    check(ERKStepSetTable(mem_, table_), "ERKStepSetTable");
    callbacks_.model = &model;
    check(ERKStepSetUserData(mem_, &callbacks_), "ERKStepSetUserData");
    check(ERKStepSetErrHandlerFn(mem_, detail::record_error, &error_), "ERKStepSetErrHandlerFn");
    check(ERKStepSetFixedStep(mem_, 1e-4), "ERKStepSetFixedStep");
    check(ERKStepSetMaxNumSteps(mem_, 100L * substeps_), "ERKStepSetMaxNumSteps");
    check(ERKStepRootInit(mem_, kRootCount, detail::model_roots), "ERKStepRootInit");
    check(ERKStepSetNoInactiveRootWarn(mem_), "ERKStepSetNoInactiveRootWarn");
  }

  ~FastIntegrator() override {
    ERKStepFree(&mem_);
    ARKodeButcherTable_Free(table_);
    N_VDestroy(y_);
  }

  void restart(double t_s, const StateVector& y) override {
    detail::copy_in(y, y_);
    ERKStepReset(mem_, t_s, y_);
  }

  Advance advance(double t_end_s, double& t_s, StateVector& y) override {
    ERKStepSetFixedStep(mem_, (t_end_s - t_s) / substeps_);
    ERKStepSetStopTime(mem_, t_end_s);
    double t_reached = t_s;
    long steps_before = 0, steps_after = 0;
    ERKStepGetNumSteps(mem_, &steps_before);
    const int flag = ERKStepEvolve(mem_, t_end_s, y_, &t_reached, ARK_NORMAL);
    ERKStepGetNumSteps(mem_, &steps_after);
    steps_ += steps_after - steps_before;
    detail::copy_out(y_, y);
    t_s = t_reached;
    if (flag == ARK_ROOT_RETURN) return Advance::root;
    if (flag < 0) return Advance::failed;
    t_s = t_end_s;  // ARK_SUCCESS / ARK_TSTOP_RETURN land on t_end exactly
    return Advance::reached;
  }

  void prepare(const StateVector& y) override {
    restart(0.0, y);
    StateVector scratch = y;
    double t = 0.0;
    advance(1e-6, t, scratch);
    steps_ = 0;
    callbacks_.rhs_evaluations = callbacks_.root_evaluations = 0;
  }

  IntegratorStats stats() const override {
    return IntegratorStats{steps_, callbacks_.rhs_evaluations, callbacks_.root_evaluations};
  }

  const char* last_error() const override { return error_.text.data(); }

 private:
  void check(int flag, const char* what) {
    if (flag != 0) throw std::runtime_error(std::string("fast integrator: ") + what + " failed");
  }

  detail::SundialsContext context_;
  detail::ErrorText error_;
  detail::Callbacks callbacks_;
  long steps_ = 0;
  N_Vector y_ = nullptr;
  void* mem_ = nullptr;
  ARKodeButcherTable table_ = nullptr;
  int substeps_;
};

}  // namespace

std::unique_ptr<PlantIntegrator> make_fast_integrator(const PlantModel& model, int substeps) {
  return std::make_unique<FastIntegrator>(model, substeps);
}

}  // namespace gondola::sim
