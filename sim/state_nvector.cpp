#include "sim/state_nvector.hpp"

#include <cmath>

#include "sim/plant_model.hpp"

namespace gondola::sim {
namespace {

constexpr int N = kStateSize;

struct Content {
  double v[N] = {};
};

double* d(N_Vector x) { return static_cast<Content*>(x->content)->v; }

N_Vector_ID vector_id(N_Vector) { return SUNDIALS_NVEC_CUSTOM; }
sunindextype length(N_Vector) { return N; }
double* array_pointer(N_Vector x) { return d(x); }

void destroy(N_Vector x) {
  if (!x) return;
  delete static_cast<Content*>(x->content);
  x->content = nullptr;
  N_VFreeEmpty(x);
}

N_Vector clone(N_Vector w) {
  N_Vector x = N_VNewEmpty(w->sunctx);
  if (!x) return nullptr;
  if (N_VCopyOps(w, x) != 0) {
    N_VFreeEmpty(x);
    return nullptr;
  }
  x->content = new Content{};
  return x;
}

void space(N_Vector, sunindextype* lrw, sunindextype* liw) {
  *lrw = N;
  *liw = 1;
}

void linear_sum(double a, N_Vector x, double b, N_Vector y, N_Vector z) {
  // N_VSerial's special cases (a or b = +-1, z aliasing x or y) give the same values.
  const double *xd = d(x), *yd = d(y);
  double* zd = d(z);
  for (int i = 0; i < N; ++i) zd[i] = a * xd[i] + b * yd[i];
}

void constant(double c, N_Vector z) {
  double* zd = d(z);
  for (int i = 0; i < N; ++i) zd[i] = c;
}

void product(N_Vector x, N_Vector y, N_Vector z) {
  const double *xd = d(x), *yd = d(y);
  double* zd = d(z);
  for (int i = 0; i < N; ++i) zd[i] = xd[i] * yd[i];
}

void divide(N_Vector x, N_Vector y, N_Vector z) {
  const double *xd = d(x), *yd = d(y);
  double* zd = d(z);
  for (int i = 0; i < N; ++i) zd[i] = xd[i] / yd[i];
}

void scale(double c, N_Vector x, N_Vector z) {
  const double* xd = d(x);
  double* zd = d(z);
  for (int i = 0; i < N; ++i) zd[i] = c * xd[i];
}

void absolute(N_Vector x, N_Vector z) {
  const double* xd = d(x);
  double* zd = d(z);
  for (int i = 0; i < N; ++i) zd[i] = std::fabs(xd[i]);
}

void inverse(N_Vector x, N_Vector z) {
  const double* xd = d(x);
  double* zd = d(z);
  for (int i = 0; i < N; ++i) zd[i] = 1.0 / xd[i];
}

void add_constant(N_Vector x, double b, N_Vector z) {
  const double* xd = d(x);
  double* zd = d(z);
  for (int i = 0; i < N; ++i) zd[i] = xd[i] + b;
}

double dot(N_Vector x, N_Vector y) {
  const double *xd = d(x), *yd = d(y);
  double sum = 0.0;
  for (int i = 0; i < N; ++i) sum += xd[i] * yd[i];
  return sum;
}

double max_norm(N_Vector x) {
  const double* xd = d(x);
  double m = 0.0;
  for (int i = 0; i < N; ++i) m = std::fabs(xd[i]) > m ? std::fabs(xd[i]) : m;
  return m;
}

// Sum of (x w)^2 over the components whose mask is > 0 (all of them without a mask).
double weighted_squares(N_Vector x, N_Vector w, N_Vector mask = nullptr) {
  const double *xd = d(x), *wd = d(w), *md = mask ? d(mask) : nullptr;
  double sum = 0.0;
  for (int i = 0; i < N; ++i) {
    if (md && md[i] <= 0.0) continue;
    const double p = xd[i] * wd[i];
    sum += p * p;
  }
  return sum;
}

double wrms_norm(N_Vector x, N_Vector w) { return std::sqrt(weighted_squares(x, w) / N); }
double wrms_norm_mask(N_Vector x, N_Vector w, N_Vector id) { return std::sqrt(weighted_squares(x, w, id) / N); }

double minimum(N_Vector x) {
  const double* xd = d(x);
  double m = xd[0];
  for (int i = 1; i < N; ++i) m = xd[i] < m ? xd[i] : m;
  return m;
}

double wl2_norm(N_Vector x, N_Vector w) { return std::sqrt(weighted_squares(x, w)); }

double l1_norm(N_Vector x) {
  const double* xd = d(x);
  double sum = 0.0;
  for (int i = 0; i < N; ++i) sum += std::fabs(xd[i]);
  return sum;
}

void compare(double c, N_Vector x, N_Vector z) {
  const double* xd = d(x);
  double* zd = d(z);
  for (int i = 0; i < N; ++i) zd[i] = std::fabs(xd[i]) >= c ? 1.0 : 0.0;
}

booleantype inverse_test(N_Vector x, N_Vector z) {
  const double* xd = d(x);
  double* zd = d(z);
  booleantype ok = SUNTRUE;
  for (int i = 0; i < N; ++i) {
    if (xd[i] == 0.0) {
      ok = SUNFALSE;
    } else {
      zd[i] = 1.0 / xd[i];
    }
  }
  return ok;
}

// z = sum c[i] X[i], term by term over i with each term's components (N_VSerial's order, which
// also decides what an aliased z means).
int linear_combination(int nvec, double* c, N_Vector* X, N_Vector z) {
  if (nvec < 1) return -1;
  if (nvec == 1) return scale(c[0], X[0], z), 0;
  if (nvec == 2) return linear_sum(c[0], X[0], c[1], X[1], z), 0;  // element by element, as N_VSerial
  double* zd = d(z);
  const double* x0 = d(X[0]);
  for (int j = 0; j < N; ++j) zd[j] = c[0] * x0[j];
  for (int i = 1; i < nvec; ++i) {
    const double* xi = d(X[i]);
    for (int j = 0; j < N; ++j) zd[j] += c[i] * xi[j];
  }
  return 0;
}

int scale_add_multi(int nvec, double* a, N_Vector x, N_Vector* Y, N_Vector* Z) {
  if (nvec < 1) return -1;
  const double* xd = d(x);
  for (int i = 0; i < nvec; ++i) {
    const double* yd = d(Y[i]);
    double* zd = d(Z[i]);
    for (int j = 0; j < N; ++j) zd[j] = a[i] * xd[j] + yd[j];
  }
  return 0;
}

}  // namespace

N_Vector make_state_nvector(SUNContext ctx) {
  N_Vector x = N_VNewEmpty(ctx);
  if (!x) return nullptr;
  N_Vector_Ops o = x->ops;
  o->nvgetvectorid = vector_id;
  o->nvclone = clone;
  o->nvdestroy = destroy;
  o->nvspace = space;
  o->nvgetarraypointer = array_pointer;
  o->nvgetlength = length;
  o->nvlinearsum = linear_sum;
  o->nvconst = constant;
  o->nvprod = product;
  o->nvdiv = divide;
  o->nvscale = scale;
  o->nvabs = absolute;
  o->nvinv = inverse;
  o->nvaddconst = add_constant;
  o->nvdotprod = dot;
  o->nvmaxnorm = max_norm;
  o->nvwrmsnorm = wrms_norm;
  o->nvwrmsnormmask = wrms_norm_mask;
  o->nvmin = minimum;
  o->nvwl2norm = wl2_norm;
  o->nvl1norm = l1_norm;
  o->nvcompare = compare;
  o->nvinvtest = inverse_test;
  o->nvlinearcombination = linear_combination;
  o->nvscaleaddmulti = scale_add_multi;
  x->content = new Content{};
  return x;
}

}  // namespace gondola::sim
