#pragma once
// The two ways the plant integrates its model (both SUNDIALS, same equations, same events):
//  - fast: ARKODE ERKStep, classical RK4 with a fixed step aligned to the tick (no error test,
//    so the zero-order-held inputs may jump at every tick), root-finding for stick/slip in the
//    steps that may hold a root;
//  - reference: CVODE BDF with a tight tolerance, stopping at every tick.
// Both are created (and allocate) once; restart() and advance() never allocate.
#include <cstdint>
#include <memory>

#include "sim/plant_model.hpp"

namespace gondola::sim {

enum class Advance { reached, root, failed };

// Parameter `integrator` of the plant: the fast fixed-step one for closed loops, the reference
// one (tight tolerances) to check it.
enum class PlantIntegratorKind : uint8_t { fast = 0, reference = 1 };

// What made the right-hand side jump since the last advance.
enum class Discontinuity : uint8_t {
  inputs,  // the held inputs changed; the state is continuous
  state,   // y was edited or the contact changed (the root functions are other functions)
};

struct IntegratorStats {
  long steps = 0;
  long rhs_evaluations = 0;
  long root_evaluations = 0;
  long root_searches = 0;  // fast: intervals taken again with root-finding (they may hold a root)
};

class PlantIntegrator {
 public:
  virtual ~PlantIntegrator() = default;
  // The right-hand side jumped at t: the next advance starts from (t, y) without the history
  // that no longer holds.
  virtual void restart(double t_s, const StateVector& y, Discontinuity what) = 0;
  // Integrates towards t_end; stops early on a root (then t < t_end). y and t are updated.
  virtual Advance advance(double t_end_s, double& t_s, StateVector& y) = 0;
  virtual IntegratorStats stats() const = 0;
  // Does whatever allocates on a solver's first use (ARKODE's work vectors at its first evolve)
  // from state y, then forgets it: counters back to zero, a restart() due. Called before start.
  virtual void prepare(const StateVector& y) = 0;
  // The solver's last error text ("" if none), kept in a fixed buffer.
  virtual const char* last_error() const = 0;
};

// substeps: RK4 steps per tick.
std::unique_ptr<PlantIntegrator> make_fast_integrator(const PlantModel& model, int substeps);
// rtol: CVODE's relative tolerance; absolute tolerances are scaled to the states' units.
std::unique_ptr<PlantIntegrator> make_reference_integrator(const PlantModel& model, double rtol);

}  // namespace gondola::sim
