// Fast integrator: ARKODE ERKStep, classical RK4 at a fixed step of (interval)/substeps, landing
// exactly on the tick through the stop time. No error test: with a fixed step the zero-order-held
// inputs may jump at every tick. Three things make it cheap enough for 13 kHz:
//  - The tableau has an unused first stage (c = 0, no weight) before RK4's four. SUNDIALS 6.4
//    takes a step's first stage from the end of the previous one (for RK4, whose last node is
//    c = 1, it copies f(t_n+h, y_n + h k3), which is not f(t_{n+1}, y_{n+1})), so with the plain
//    tableau every step needed an ERKStepReset to be classical RK4. Here RK4's first stage is
//    evaluated afresh, at y_n with the inputs now held: a jump of the inputs needs no restart.
//  - Two ERKStep instances, identical but for root-finding. ARKODE's root machinery (stop tests,
//    interpolated root checks) costs as much as the step itself; a stick/slip root can only lie
//    in a step whose contact functions change sign or reach zero over it, which the model tells
//    from g at both ends. Such rare steps are taken again from the same start by the instance
//    with ERKStepRootInit, which locates the root exactly as before; the others are bit for bit
//    the steps it would have taken.
//  - Restarts (ERKStepReset) only when the state was edited or the contact changed, since the
//    root functions are then other functions.
#include <arkode/arkode_erkstep.h>

#include <stdexcept>
#include <string>

#include "sim/plant_integrator.hpp"
#include "sim/state_nvector.hpp"
#include "sim/sundials_support.hpp"

namespace gondola::sim {
namespace {

bool may_hold_root(const double* g_start, const double* g_end) {
  for (int i = 0; i < kRootCount; ++i)
    if (g_start[i] == 0.0 || g_end[i] == 0.0 || (g_start[i] < 0.0) != (g_end[i] < 0.0)) return true;
  return false;
}

// One ERKStep instance with the RK4 tableau above, its own state vector, optionally root-finding.
class Stepper {
 public:
  Stepper(SUNContext ctx, detail::Callbacks& callbacks, detail::ErrorText& error, ARKodeButcherTable table,
          int substeps, bool with_roots) {
    y_ = make_state_nvector(ctx);  // ARKODE's work vectors are its clones
    if (!y_) throw std::runtime_error("fast integrator: make_state_nvector failed");
    mem_ = ERKStepCreate(detail::model_rhs, 0.0, y_, ctx);
    if (!mem_) throw std::runtime_error("fast integrator: ERKStepCreate failed");
    check(ERKStepSetTable(mem_, table), "ERKStepSetTable");
    check(ERKStepSetUserData(mem_, &callbacks), "ERKStepSetUserData");
    check(ERKStepSetErrHandlerFn(mem_, detail::record_error, &error), "ERKStepSetErrHandlerFn");
    check(ERKStepSetFixedStep(mem_, 1e-4), "ERKStepSetFixedStep");
    check(ERKStepSetMaxNumSteps(mem_, 100L * substeps), "ERKStepSetMaxNumSteps");
    if (with_roots) {
      check(ERKStepRootInit(mem_, kRootCount, detail::model_roots), "ERKStepRootInit");
      check(ERKStepSetNoInactiveRootWarn(mem_), "ERKStepSetNoInactiveRootWarn");
    }
  }
  ~Stepper() {
    ERKStepFree(&mem_);
    N_VDestroy(y_);
  }
  Stepper(const Stepper&) = delete;
  Stepper& operator=(const Stepper&) = delete;

  void reset(double t_s, const StateVector& y) {
    detail::copy_in(y, y_);
    ERKStepReset(mem_, t_s, y_);
  }

  // `substeps` steps of (t_end - t_start)/substeps, one at a time, stopping early on a root.
  // No stop time: ARKODE would then interpolate its Hermite polynomial at t_end instead of
  // returning the step's own result. Returns ARKODE's flag; y and t get where it stopped.
  int evolve(double t_end_s, int substeps, double t_start_s, double& t_s, StateVector& y, long& steps) {
    ERKStepSetFixedStep(mem_, (t_end_s - t_start_s) / substeps);
    long before = 0, after = 0;
    ERKStepGetNumSteps(mem_, &before);
    int flag = ARK_SUCCESS;
    for (int i = 0; i < substeps && flag == ARK_SUCCESS; ++i) flag = ERKStepEvolve(mem_, t_end_s, y_, &t_s, ARK_ONE_STEP);
    ERKStepGetNumSteps(mem_, &after);
    steps += after - before;
    detail::copy_out(y_, y);
    return flag;
  }

 private:
  static void check(int flag, const char* what) {
    if (flag != 0) throw std::runtime_error(std::string("fast integrator: ") + what + " failed");
  }
  N_Vector y_ = nullptr;
  void* mem_ = nullptr;
};

ARKodeButcherTable make_tableau() {
  // Stage 0 is never evaluated by ERKStep (it is the previous step's copy) and weighs nothing;
  // stages 1-4 are classical RK4.
  const double c[5] = {0.0, 0.0, 0.5, 0.5, 1.0};
  double a[25] = {};
  a[2 * 5 + 1] = 0.5;
  a[3 * 5 + 2] = 0.5;
  a[4 * 5 + 3] = 1.0;
  const double b[5] = {0.0, 1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0};
  ARKodeButcherTable table =
      ARKodeButcherTable_Create(5, 4, 0, const_cast<double*>(c), a, const_cast<double*>(b), nullptr);
  if (!table) throw std::runtime_error("fast integrator: ARKodeButcherTable_Create failed");
  return table;
}

class FastIntegrator final : public PlantIntegrator {
 public:
  FastIntegrator(const PlantModel& model, int substeps)
      : model_(model),
        substeps_(substeps < 1 ? 1 : substeps),
        table_(make_tableau()),
        plain_(context_.ctx, callbacks_, error_, table_, substeps_, false),
        rooted_(context_.ctx, callbacks_, error_, table_, substeps_, true) {
    callbacks_.model = &model;
  }

  ~FastIntegrator() override { ARKodeButcherTable_Free(table_); }

  // The plain instance goes on from where it stopped, which is the (t, y) advance() is given
  // unless y was edited or the contact changed (other root functions): then it starts afresh.
  // A jump of the inputs alone needs nothing (each step's first stage is evaluated anew).
  void restart(double, const StateVector&, Discontinuity what) override {
    if (what == Discontinuity::state) plain_is_current_ = false;
  }

  Advance advance(double t_end_s, double& t_s, StateVector& y) override {
    const double t_start = t_s;
    const StateVector y_start = y;
    if (!plain_is_current_) {
      plain_.reset(t_start, y_start);
      plain_is_current_ = true;
    }
    double g_start[kRootCount], g_end[kRootCount];
    model_.roots(y_start.data(), g_start);
    int flag = plain_.evolve(t_end_s, substeps_, t_start, t_s, y, steps_);
    if (flag >= 0) {
      model_.roots(y.data(), g_end);
      if (!may_hold_root(g_start, g_end)) return landed(t_end_s, t_s);
    }
    // Again from the start, with root-finding; whatever it ends on, plain_ starts afresh after.
    plain_is_current_ = false;
    ++root_searches_;
    rooted_.reset(t_start, y_start);
    t_s = t_start;
    y = y_start;
    flag = rooted_.evolve(t_end_s, substeps_, t_start, t_s, y, steps_);
    if (flag == ARK_ROOT_RETURN) return Advance::root;
    if (flag < 0) return Advance::failed;
    return landed(t_end_s, t_s);
  }

  void prepare(const StateVector& y) override {
    // Both instances allocate their work vectors at their first evolve.
    for (Stepper* s : {&plain_, &rooted_}) {
      s->reset(0.0, y);
      StateVector scratch = y;
      double t = 0.0;
      s->evolve(1e-6, substeps_, 0.0, t, scratch, steps_);
    }
    plain_is_current_ = false;
    steps_ = root_searches_ = 0;
    callbacks_.rhs_evaluations = callbacks_.root_evaluations = 0;
  }

  IntegratorStats stats() const override {
    return IntegratorStats{steps_, callbacks_.rhs_evaluations, callbacks_.root_evaluations, root_searches_};
  }

  const char* last_error() const override { return error_.text.data(); }

 private:
  static Advance landed(double t_end_s, double& t_s) {
    t_s = t_end_s;  // ARKODE's own t is t_start + h summed, t_end up to rounding; nothing depends on t
    return Advance::reached;
  }

  const PlantModel& model_;
  detail::SundialsContext context_;
  detail::ErrorText error_;
  detail::Callbacks callbacks_;
  long steps_ = 0;
  long root_searches_ = 0;
  int substeps_;
  ARKodeButcherTable table_;
  Stepper plain_, rooted_;
  bool plain_is_current_ = false;
};

}  // namespace

std::unique_ptr<PlantIntegrator> make_fast_integrator(const PlantModel& model, int substeps) {
  return std::make_unique<FastIntegrator>(model, substeps);
}

}  // namespace gondola::sim
