// The plant's fixed-size N_Vector gives, operation by operation, the very bits SUNDIALS' serial
// vector gives (so swapping it in cannot move a closed-loop result), and ARKODE accepts it.
#include <gtest/gtest.h>

#include <arkode/arkode_erkstep.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <cstring>
#include <random>

#include "sim/plant_model.hpp"
#include "sim/state_nvector.hpp"

namespace gondola::sim::test {
namespace {

struct Pair {
  N_Vector ours, serial;
};

class StateNVector : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_EQ(SUNContext_Create(nullptr, &ctx_), 0); }
  void TearDown() override {
    for (Pair& p : made_) {
      N_VDestroy(p.ours);
      N_VDestroy(p.serial);
    }
    SUNContext_Free(&ctx_);
  }
  // The same values in both kinds; mixed signs and magnitudes, a zero in `with_zero` ones.
  Pair make(bool with_zero = false) {
    Pair p{make_state_nvector(ctx_), N_VNew_Serial(kStateSize, ctx_)};
    for (int i = 0; i < kStateSize; ++i) {
      const double v = (with_zero && i == 3) ? 0.0 : std::ldexp(dist_(rng_), static_cast<int>(i * 7 % 11) - 5);
      N_VGetArrayPointer(p.ours)[i] = N_VGetArrayPointer(p.serial)[i] = v;
    }
    made_.push_back(p);
    return p;
  }
  static void expect_same_bits(const Pair& p, const char* what) {
    EXPECT_EQ(std::memcmp(N_VGetArrayPointer(p.ours), N_VGetArrayPointer(p.serial), sizeof(double) * kStateSize), 0)
        << what;
  }
  static void expect_same_bits(double a, double b, const char* what) {
    EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0) << what << ": " << a << " vs " << b;
  }

  SUNContext ctx_ = nullptr;
  std::mt19937_64 rng_{42};
  std::uniform_real_distribution<double> dist_{-3.0, 3.0};
  std::vector<Pair> made_;
};

TEST_F(StateNVector, ElementwiseOperationsGiveTheSerialBits) {
  const Pair x = make(), y = make(), z = make(), w = make();
  for (double a : {1.0, -1.0, 0.37}) {
    for (double b : {1.0, -1.0, -2.5}) {
      N_VLinearSum(a, x.ours, b, y.ours, z.ours);
      N_VLinearSum(a, x.serial, b, y.serial, z.serial);
      expect_same_bits(z, "linear sum");
      N_VLinearSum(a, x.ours, b, z.ours, z.ours);  // z aliasing y, as ARKODE does
      N_VLinearSum(a, x.serial, b, z.serial, z.serial);
      expect_same_bits(z, "linear sum into y");
    }
  }
  N_VScale(-0.7, x.ours, z.ours), N_VScale(-0.7, x.serial, z.serial), expect_same_bits(z, "scale");
  N_VProd(x.ours, y.ours, z.ours), N_VProd(x.serial, y.serial, z.serial), expect_same_bits(z, "prod");
  N_VDiv(x.ours, y.ours, z.ours), N_VDiv(x.serial, y.serial, z.serial), expect_same_bits(z, "div");
  N_VAbs(x.ours, z.ours), N_VAbs(x.serial, z.serial), expect_same_bits(z, "abs");
  N_VInv(x.ours, z.ours), N_VInv(x.serial, z.serial), expect_same_bits(z, "inv");
  N_VAddConst(x.ours, 0.3, z.ours), N_VAddConst(x.serial, 0.3, z.serial), expect_same_bits(z, "add const");
  N_VCompare(0.5, x.ours, z.ours), N_VCompare(0.5, x.serial, z.serial), expect_same_bits(z, "compare");
  N_VConst(2.5, z.ours), N_VConst(2.5, z.serial), expect_same_bits(z, "const");
  N_VAbs(w.ours, w.ours), N_VAbs(w.serial, w.serial);
  expect_same_bits(N_VWrmsNorm(x.ours, w.ours), N_VWrmsNorm(x.serial, w.serial), "wrms norm");
  expect_same_bits(N_VWrmsNormMask(x.ours, w.ours, y.ours), N_VWrmsNormMask(x.serial, w.serial, y.serial),
                   "wrms norm mask");
  expect_same_bits(N_VWL2Norm(x.ours, w.ours), N_VWL2Norm(x.serial, w.serial), "wl2 norm");
  expect_same_bits(N_VDotProd(x.ours, y.ours), N_VDotProd(x.serial, y.serial), "dot");
  expect_same_bits(N_VMaxNorm(x.ours), N_VMaxNorm(x.serial), "max norm");
  expect_same_bits(N_VMin(x.ours), N_VMin(x.serial), "min");
  expect_same_bits(N_VL1Norm(x.ours), N_VL1Norm(x.serial), "l1 norm");
  const Pair zero = make(true);
  EXPECT_EQ(N_VInvTest(zero.ours, z.ours), N_VInvTest(zero.serial, z.serial));
  EXPECT_FALSE(N_VInvTest(zero.ours, z.ours));
}

TEST_F(StateNVector, LinearCombinationsGiveTheSerialBitsForEveryLength) {
  Pair xs[6] = {make(), make(), make(), make(), make(), make()};
  const Pair z = make();
  double c[6] = {1.0, 0.0, -0.25, 1.0 / 3.0, 1.0 / 6.0, -1.0};
  for (int nvec = 1; nvec <= 6; ++nvec) {
    N_Vector ours[6], serial[6];
    for (int i = 0; i < nvec; ++i) ours[i] = xs[i].ours, serial[i] = xs[i].serial;
    N_VLinearCombination(nvec, c, ours, z.ours);
    N_VLinearCombination(nvec, c, serial, z.serial);
    expect_same_bits(z, "linear combination");
    ours[0] = z.ours, serial[0] = z.serial;  // z is also the first term
    N_VLinearCombination(nvec, c, ours, z.ours);
    N_VLinearCombination(nvec, c, serial, z.serial);
    expect_same_bits(z, "linear combination into X[0]");
  }
}

TEST_F(StateNVector, ClonesAreIndependentVectorsOfTheSameKind) {
  const Pair x = make();
  N_Vector copy = N_VClone(x.ours);
  ASSERT_NE(copy, nullptr);
  EXPECT_EQ(N_VGetLength(copy), kStateSize);
  EXPECT_EQ(N_VGetVectorID(copy), SUNDIALS_NVEC_CUSTOM);
  N_VScale(1.0, x.ours, copy);
  N_VConst(0.0, x.ours);
  EXPECT_NE(N_VGetArrayPointer(copy)[0], 0.0);
  N_VDestroy(copy);
}

int decay_rhs(double, N_Vector y, N_Vector dy, void*) {
  for (int i = 0; i < kStateSize; ++i) N_VGetArrayPointer(dy)[i] = -N_VGetArrayPointer(y)[i];
  return 0;
}

TEST_F(StateNVector, ArkodeStepsWithItAsWithTheSerialVector) {
  const Pair y = make();
  void* ours = ERKStepCreate(decay_rhs, 0.0, y.ours, ctx_);
  void* serial = ERKStepCreate(decay_rhs, 0.0, y.serial, ctx_);
  ASSERT_NE(ours, nullptr);
  ASSERT_NE(serial, nullptr);
  for (void* mem : {ours, serial}) {
    ASSERT_EQ(ERKStepSetFixedStep(mem, 1e-3), 0);
    ASSERT_EQ(ERKStepSetTableNum(mem, ARKODE_ZONNEVELD_5_3_4), 0);
  }
  double t_ours = 0.0, t_serial = 0.0;
  for (int k = 1; k <= 50; ++k) {
    ASSERT_GE(ERKStepEvolve(ours, k * 1e-3, y.ours, &t_ours, ARK_ONE_STEP), 0);
    ASSERT_GE(ERKStepEvolve(serial, k * 1e-3, y.serial, &t_serial, ARK_ONE_STEP), 0);
  }
  expect_same_bits(y, "after 50 ERK steps");
  ERKStepFree(&ours);
  ERKStepFree(&serial);
}

}  // namespace
}  // namespace gondola::sim::test
