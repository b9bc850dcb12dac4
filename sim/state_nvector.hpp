#pragma once
// A SUNDIALS N_Vector of exactly kStateSize doubles, for the fast integrator. SUNDIALS lets an
// application supply its vectors; the serial ones are written for any length, and for 7 states
// their loop set-up costs more than the arithmetic (~780 instructions per 5-term linear
// combination, ~60% of an ERKStep step at 13 kHz). These do the same operations, in the same
// order of terms (so results are bit for bit those of N_VSerial), with the length known to
// the compiler. The operations ARKODE needs are provided; the rest fall back to SUNDIALS'
// defaults, which are built on these.
#include <nvector/nvector_serial.h>  // N_VGetArrayPointer and friends
#include <sundials/sundials_nvector.h>

namespace gondola::sim {

// A new vector of kStateSize zeros (allocates; call before start). Free with N_VDestroy.
N_Vector make_state_nvector(SUNContext ctx);

}  // namespace gondola::sim
