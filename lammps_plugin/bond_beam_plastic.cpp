/* bond_style beam/plastic (see bond_beam_plastic.h and docs/bond-mapping.md, section 8).

   Sphere 1 is the lower tag of a bond, sphere 2 the higher; R_k their orientations
   (atom->quat, body -> lab), x_k their centres. At the bond's first evaluation its state
   records r0 = |x2 - x1|, the axis n0 = (x2 - x1)/r0 in each sphere's frame (a1, a2), and
   the relative orientation C = R1^T R2. The elastic energy is

     E = 1/4 sum_k [k_a (s_k - u_p)^2 + k_s |e_k - s_k a_k|^2]         (axial, chord shear)
       + 1/2 k_t (phi.a1)^2 + 1/2 k_b |phi - (phi.a1) a1|^2             (twist, bending)

   with the chord displacement D = x2 - x1 - r0/2 (R1 a1 + R2 a2), e_k = R_k^T D, s_k = e_k.a_k,
   and the relative rotation phi = log(R1^T R2 C^T) (body-1 frame, total form). Forces and
   torques are its exact gradient, so an elastic connector conserves energy at any rotation;
   linearised, E is the four springs of harness/model/bonds.stiffness_matrix.

   Plasticity, mode by mode as YADE's connector (yade_scripts/bonds.py): tension yields at
   N_y (u_p grows, compression never yields), the bending moment is capped at M_p and the
   twisting moment at T_p (the excess rotation goes into C; theta_p, phi_p accumulate its
   magnitude), shear stays elastic. The connector fails when
   eps_p = u_p/L + theta_p d/(2L) + phi_p d/(2 sqrt3 L) reaches eps_f; its forces of that step
   still act (as in YADE), then it is removed from both spheres and logged. */
#include "bond_beam_plastic.h"

#include "atom.h"
#include "beam_math.h"
#include "comm.h"
#include "error.h"
#include "fix_beam_plastic_state.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"

#include <cmath>
#include <cstring>
#include <string>

using namespace LAMMPS_NS;
using namespace BeamMath;

using FS = FixBeamPlasticState;
static const char *FIX_ID = "BEAM_PLASTIC_STATE";
static constexpr double PI = 3.14159265358979323846;

// the connector's circular section
static inline double section_area(double d)
{
  return 0.25 * PI * d * d;
}

static const char *FIX_STYLE = "BEAM/PLASTIC/STATE";

/* ---------------------------------------------------------------------- */

BondBeamPlastic::BondBeamPlastic(LAMMPS *_lmp) :
    Bond(_lmp), ka(nullptr), ks(nullptr), kb(nullptr), kt(nullptr), Ny(nullptr), Mp(nullptr),
    Tp(nullptr), epsf(nullptr), Lb(nullptr), db(nullptr), log_every(1), fibre(0),
    fix_state(nullptr)
{
  partial_flag = 1;    // broken bonds leave the bond lists
  writedata = 0;
  single_extra = 8;
  svector = new double[single_extra];
}

BondBeamPlastic::~BondBeamPlastic()
{
  delete[] svector;
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(ka);
    memory->destroy(ks);
    memory->destroy(kb);
    memory->destroy(kt);
    memory->destroy(Ny);
    memory->destroy(Mp);
    memory->destroy(Tp);
    memory->destroy(epsf);
    memory->destroy(Lb);
    memory->destroy(db);
  }
}

void BondBeamPlastic::allocate()
{
  allocated = 1;
  const int np1 = atom->nbondtypes + 1;
  memory->create(ka, np1, "bond:ka");
  memory->create(ks, np1, "bond:ks");
  memory->create(kb, np1, "bond:kb");
  memory->create(kt, np1, "bond:kt");
  memory->create(Ny, np1, "bond:Ny");
  memory->create(Mp, np1, "bond:Mp");
  memory->create(Tp, np1, "bond:Tp");
  memory->create(epsf, np1, "bond:epsf");
  memory->create(Lb, np1, "bond:Lb");
  memory->create(db, np1, "bond:db");
  memory->create(setflag, np1, "bond:setflag");
  for (int i = 1; i < np1; i++) setflag[i] = 0;
}

/* ----------------------------------------------------------------------
   bond_style beam/plastic [log N] [yield hinge|fibre]   (N: steps between the broken-bond
   log's outputs; yield: the reading of first yield, docs/bond-mapping.md section 11)
------------------------------------------------------------------------- */

void BondBeamPlastic::settings(int narg, char **arg)
{
  int iarg = 0;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "log") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "bond_style beam/plastic: log needs a value");
      log_every = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (log_every <= 0) error->all(FLERR, "bond_style beam/plastic: log N needs N > 0");
      iarg += 2;
    } else if (strcmp(arg[iarg], "yield") == 0) {
      if (iarg + 2 > narg) error->all(FLERR, "bond_style beam/plastic: yield needs hinge or fibre");
      if (strcmp(arg[iarg + 1], "hinge") == 0)
        fibre = 0;
      else if (strcmp(arg[iarg + 1], "fibre") == 0)
        fibre = 1;
      else
        error->all(FLERR, "bond_style beam/plastic: yield {} (allowed: hinge, fibre)", arg[iarg + 1]);
      iarg += 2;
    } else
      error->all(FLERR, "bond_style beam/plastic: unknown keyword {}", arg[iarg]);
  }
  ensure_fix();
}

void BondBeamPlastic::ensure_fix()
{
  Fix *f = modify->get_fix_by_id(FIX_ID);
  const int nv = fibre ? FS::NVMAX : FS::NV0;
  if (!f) f = modify->add_fix(fmt::format("{} all {} {} {}", FIX_ID, FIX_STYLE, log_every, nv));
  if (strcmp(f->style, FIX_STYLE) != 0)
    error->all(FLERR, "Bond style beam/plastic: fix ID {} is taken by another fix style", FIX_ID);
  fix_state = dynamic_cast<FixBeamPlasticState *>(f);
  if (!fix_state) error->all(FLERR, "Bond style beam/plastic: cannot use its fix {}", FIX_ID);
  if (fix_state->nv != nv)
    error->all(FLERR, "Bond style beam/plastic: its state was made for the other yield reading");
  f->nevery = log_every;
  f->local_freq = log_every;
}

/* ----------------------------------------------------------------------
   bond_coeff T k_a k_s k_b k_t N_y M_p T_p eps_f L d
   (SI: N/m N/m N.m N.m N N.m N.m - m m); N_y, M_p, T_p, eps_f may be "inf" (that mode elastic,
   never fails)
------------------------------------------------------------------------- */

static double value_or_inf(const char *s, LAMMPS *lmp)
{
  if (strcmp(s, "inf") == 0 || strcmp(s, "INF") == 0) return HUGE_VAL;
  return utils::numeric(FLERR, s, false, lmp);
}

void BondBeamPlastic::coeff(int narg, char **arg)
{
  if (narg != 11)
    error->all(FLERR,
               "bond_coeff for beam/plastic: T k_a k_s k_b k_t N_y M_p T_p eps_f L d "
               "(11 values, {} given)",
               narg);
  if (!allocated) allocate();
  int ilo, ihi;
  utils::bounds(FLERR, arg[0], 1, atom->nbondtypes, ilo, ihi, error);
  double v[10];
  for (int k = 0; k < 4; k++) v[k] = utils::numeric(FLERR, arg[k + 1], false, lmp);
  for (int k = 4; k < 8; k++) v[k] = value_or_inf(arg[k + 1], lmp);
  for (int k = 8; k < 10; k++) v[k] = utils::numeric(FLERR, arg[k + 1], false, lmp);
  for (int k = 0; k < 10; k++)
    if (!(v[k] > 0.0)) error->all(FLERR, "bond_coeff for beam/plastic: every value must be > 0");
  int count = 0;
  for (int i = ilo; i <= ihi; i++) {
    ka[i] = v[0];
    ks[i] = v[1];
    kb[i] = v[2];
    kt[i] = v[3];
    Ny[i] = v[4];
    Mp[i] = v[5];
    Tp[i] = v[6];
    epsf[i] = v[7];
    Lb[i] = v[8];
    db[i] = v[9];
    setflag[i] = 1;
    count++;
  }
  if (count == 0) error->all(FLERR, "Incorrect args for bond coefficients");
}

/* ---------------------------------------------------------------------- */

void BondBeamPlastic::init_style()
{
  if (!atom->quat_flag || !atom->radius_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "Bond style beam/plastic requires atom style bpm/sphere (quat, omega, torque)");
  if (force->newton_bond)
    error->all(FLERR,
               "Bond style beam/plastic requires newton bond off (newton on off): both spheres "
               "of a connector keep its state, so that it survives migration and breaks on "
               "every rank that owns one of them");
  if (force->angle || force->dihedral || force->improper)
    error->all(FLERR, "Bond style beam/plastic cannot be used with 3,4-body interactions");
  if (atom->molecular != Atom::MOLECULAR)
    error->all(FLERR, "Bond style beam/plastic needs a molecular atom style (bpm/sphere)");
  const double *lj = force->special_lj, *cl = force->special_coul;
  if (lj[2] != 1.0 || lj[3] != 1.0 || cl[1] != 1.0 || cl[2] != 1.0 || cl[3] != 1.0 ||
      (lj[1] != 0.0 && lj[1] != 1.0))
    error->all(FLERR,
               "Bond style beam/plastic requires special_bonds lj 0|1 1 1 coul 1 1 1 (lj 0: a "
               "connector replaces its spheres' contact until it breaks; lj 1: both act)");
  ensure_fix();
}

double BondBeamPlastic::equilibrium_distance(int i)
{
  return Lb[i];
}

/* ---------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   the fibre reading (bond_style ... yield fibre): the circular section as NFIB fibres of
   elastic-perfectly plastic material (E from k_a, yield stress from N_y), each strained by
   the axial stretch and the bending rotation over the length L (uniform curvature); the
   section's axial force and bending moment are their sums, so yield begins at the outermost
   fibre (the elastic moment, 0.59 M_p for a circle) and the moment tends to M_p, axial
   force and bending interacting. Layout (unit radius): a centre fibre and 6 rings at r = k/6
   of 16 fibres; ring areas by the trapezoid rule in r, the outer ring's and the centre's
   set so that the area and the second moment are exact (first yield exact where a fibre
   lies on the bending plane, else within cos(pi/16); M_p within 2%)
------------------------------------------------------------------------- */

namespace {
constexpr int NRING = 6, NSECT = 16;
struct Layout {
  double y[FS::NFIB], z[FS::NFIB], w[FS::NFIB];    // position (unit radius), area / section
  Layout()
  {
    double ring[NRING + 1], r[NRING + 1];
    double area = 0.0, inner_I = 0.0;
    for (int k = 1; k <= NRING; k++) {
      r[k] = double(k) / NRING;
      ring[k] = 2.0 * PI * r[k] / NRING * (k == NRING ? 0.5 : 1.0);
      if (k < NRING) inner_I += ring[k] * r[k] * r[k] / 2.0;
    }
    ring[NRING] = (PI / 4.0 - inner_I) / 0.5;    // the outer ring at r = 1 carries I = pi/4
    for (int k = 1; k <= NRING; k++) area += ring[k];
    int f = 0;
    y[f] = z[f] = 0.0;
    w[f++] = (PI - area) / PI;    // the centre: the rest of the area
    for (int k = 1; k <= NRING; k++)
      for (int j = 0; j < NSECT; j++, f++) {
        const double th = (j + 0.5) * 2.0 * PI / NSECT;
        y[f] = r[k] * std::cos(th);
        z[f] = r[k] * std::sin(th);
        w[f] = ring[k] / NSECT / PI;
      }
  }
};
const Layout &layout()
{
  static const Layout l;
  return l;
}
}    // namespace

double BondBeamPlastic::fibres(int type, double sbar, const double *a1, const double *b,
                               double *st, double &N, double *M) const
{
  const Layout &ly = layout();
  const double L = Lb[type], R = 0.5 * db[type], A = section_area(db[type]);
  const double E = ka[type] * L / A, Y = Ny[type] / A;
  // the section's frame in sphere 1's body frame: e1 _|_ a1, e2 = a1 x e1
  double e1[3], e2[3], ref[3] = {1.0, 0.0, 0.0};
  if (std::fabs(a1[0]) > 0.9) ref[0] = 0.0, ref[1] = 1.0;
  cross(a1, ref, e1);
  const double ne = norm(e1);
  for (int k = 0; k < 3; k++) e1[k] /= ne;
  cross(a1, e1, e2);
  const double b1 = dot(b, e1), b2 = dot(b, e2), ea = sbar / L;
  double *ep = st + FS::FIB, *eq = st + FS::FIB + FS::NFIB;
  double Nsum = 0.0, my = 0.0, mz = 0.0, energy = 0.0, eqmax = 0.0;
  for (int f = 0; f < FS::NFIB; f++) {
    const double eps = ea + R * (ly.y[f] * b2 - ly.z[f] * b1) / L;
    double sig = E * (eps - ep[f]);
    if (std::fabs(sig) > Y) {    // return to the yield stress
      const double dp = (std::fabs(sig) - Y) / E;
      ep[f] += std::copysign(dp, sig);
      eq[f] += dp;
      sig = std::copysign(Y, sig);
    }
    if (eq[f] > eqmax) eqmax = eq[f];
    const double Af = ly.w[f] * A;
    Nsum += sig * Af;
    my += sig * Af * R * ly.y[f];
    mz += sig * Af * R * ly.z[f];
    energy += 0.5 * Af * L * sig * sig / E;
  }
  N = Nsum;
  for (int k = 0; k < 3; k++) M[k] = my * e2[k] - mz * e1[k];    // sum sig A_f (a1 x r_f)
  st[FS::THP] = eqmax;    // the fibre reading's theta_p: the outermost fibre's plastic strain
  return energy;
}

void BondBeamPlastic::init_state(int i1, int i2, double *st)
{
  double **x = atom->x, **quat = atom->quat;
  double d[3] = {x[i2][0] - x[i1][0], x[i2][1] - x[i1][1], x[i2][2] - x[i1][2]};
  const double r0 = norm(d);
  if (!(r0 > 0.0)) error->one(FLERR, "Bond style beam/plastic: two bonded spheres at one point");
  double n0[3] = {d[0] / r0, d[1] / r0, d[2] / r0};
  for (int k = 0; k < fix_state->nv; k++) st[k] = 0.0;
  st[FS::FLAG] = 1.0;
  st[FS::R0] = r0;
  qrot_inv(quat[i1], n0, st + FS::A1);
  qrot_inv(quat[i2], n0, st + FS::A2);
  double q1c[4];
  qconj(quat[i1], q1c);
  qmul(q1c, quat[i2], st + FS::QC);
  qnormalize(st + FS::QC);
}

void BondBeamPlastic::evaluate(int type, int i1, int i2, double *st, Out &o)
{
  double **x = atom->x, **quat = atom->quat;
  const double *q1 = quat[i1], *q2 = quat[i2];
  const double r0 = st[FS::R0];
  const double *a1 = st + FS::A1, *a2 = st + FS::A2;

  // ---- axial and chord shear ----------------------------------------------------------
  double p1[3], p2[3], d[3], D[3], e1[3], e2[3];
  qrot(q1, a1, p1);
  qrot(q2, a2, p2);
  for (int k = 0; k < 3; k++) {
    d[k] = x[i2][k] - x[i1][k];
    D[k] = d[k] - 0.5 * r0 * (p1[k] + p2[k]);
  }
  qrot_inv(q1, D, e1);
  qrot_inv(q2, D, e2);
  const double s1 = dot(e1, a1), s2 = dot(e2, a2), sbar = 0.5 * (s1 + s2);
  double up = st[FS::UP];
  // the fibre reading: the section's axial force and bending moment from its fibres, at the
  // relative rotation phi = log(R1^T R2 C^T) (below); k_a (sbar - up) is then that force
  double q1c[4], qcc[4], tmp[4], Dq[4], phi[3], Mfib[3] = {0.0, 0.0, 0.0}, Efib = 0.0;
  qconj(q1, q1c);
  qconj(st + FS::QC, qcc);
  qmul(q1c, q2, tmp);
  qmul(tmp, qcc, Dq);
  qlog(Dq, phi);
  if (fibre) {
    const double tw = dot(phi, a1);
    double bb[3], Nf;
    for (int k = 0; k < 3; k++) bb[k] = phi[k] - tw * a1[k];
    Efib = fibres(type, sbar, a1, bb, st, Nf, Mfib);
    up = sbar - Nf / ka[type];
  } else if (ka[type] * (sbar - up) > Ny[type])
    up = sbar - Ny[type] / ka[type];    // tension yield
  st[FS::UP] = fibre ? 0.0 : up;

  double f1[3], f2[3], F1[3], F2[3], t1[3], t2[3];
  double E = 0.0;
  for (int k = 0; k < 3; k++) {
    t1[k] = e1[k] - s1 * a1[k];
    t2[k] = e2[k] - s2 * a2[k];
    f1[k] = 0.5 * (ka[type] * (s1 - up) * a1[k] + ks[type] * t1[k]);
    f2[k] = 0.5 * (ka[type] * (s2 - up) * a2[k] + ks[type] * t2[k]);
  }
  if (fibre)    // the fibres hold the axial (and bending) energy; the ends' difference stays
    E += Efib + 0.25 * (ka[type] * ((s1 - sbar) * (s1 - sbar) + (s2 - sbar) * (s2 - sbar)) +
                        ks[type] * (dot(t1, t1) + dot(t2, t2)));
  else
    E += 0.25 * (ka[type] * ((s1 - up) * (s1 - up) + (s2 - up) * (s2 - up)) +
                 ks[type] * (dot(t1, t1) + dot(t2, t2)));
  qrot(q1, f1, F1);
  qrot(q2, f2, F2);
  double F[3] = {F1[0] + F2[0], F1[1] + F2[1], F1[2] + F2[2]};
  double c[3];
  for (int k = 0; k < 3; k++) o.F[k] = F[k];
  cross(p1, F, o.T1);
  cross(D, F1, c);
  for (int k = 0; k < 3; k++) o.T1[k] = 0.5 * r0 * o.T1[k] + c[k];
  cross(p2, F, o.T2);
  cross(D, F2, c);
  for (int k = 0; k < 3; k++) o.T2[k] = 0.5 * r0 * o.T2[k] + c[k];

  // ---- bending and twist: phi = log(R1^T R2 C^T) in sphere 1's frame (above) -----------
  double t = dot(phi, a1), b[3];
  for (int k = 0; k < 3; k++) b[k] = phi[k] - t * a1[k];
  double bm = norm(b);
  bool flowed = false;
  if (!fibre && kb[type] * bm > Mp[type]) {    // bending yield: |M_b| capped at M_p
    const double bnew = Mp[type] / kb[type];
    st[FS::THP] += bm - bnew;
    for (int k = 0; k < 3; k++) b[k] *= bnew / bm;
    bm = bnew;
    flowed = true;
  }
  if (kt[type] * std::fabs(t) > Tp[type]) {    // twist yield: |M_t| capped at T_p
    const double tnew = std::copysign(Tp[type] / kt[type], t);
    st[FS::PHP] += std::fabs(t) - std::fabs(tnew);
    t = tnew;
    flowed = true;
  }
  if (flowed) {    // the new stress-free relative orientation: R1^T R2 C^T = exp(phi)
    for (int k = 0; k < 3; k++) phi[k] = t * a1[k] + b[k];
    double qe[4], qec[4];
    qexp(phi, qe);
    qconj(qe, qec);
    qmul(qec, q1c, tmp);
    qmul(tmp, q2, st + FS::QC);
    qnormalize(st + FS::QC);
  }
  double g[3], m[3], M[3];
  for (int k = 0; k < 3; k++) g[k] = kt[type] * t * a1[k] + (fibre ? Mfib[k] : kb[type] * b[k]);
  jlinvT(phi, g, m);
  qrot(q1, m, M);
  for (int k = 0; k < 3; k++) {
    o.T1[k] += M[k];
    o.T2[k] -= M[k];
  }
  E += 0.5 * kt[type] * t * t + (fibre ? 0.0 : 0.5 * kb[type] * bm * bm);

  // ---- what it carries, and its plastic strain ------------------------------------------
  const double L = Lb[type], dd = db[type];
  // the fibre reading: the outermost fibre's equivalent plastic strain (in THP) and twist's
  st[FS::EPS] = fibre ? st[FS::THP] + st[FS::PHP] * dd / (2.0 * std::sqrt(3.0) * L)
                      : st[FS::UP] / L + st[FS::THP] * dd / (2.0 * L) +
                        st[FS::PHP] * dd / (2.0 * std::sqrt(3.0) * L);
  o.energy = E;
  o.N = ka[type] * (sbar - up);
  const double r = norm(d);
  const double Fn = dot(F, d) / r;    // force on sphere 1 along 1 -> 2
  double Fs[3];
  for (int k = 0; k < 3; k++) Fs[k] = F[k] - Fn * d[k] / r;
  o.V = norm(Fs);
  o.Mb = fibre ? norm(Mfib) : kb[type] * bm;
  o.Mt = kt[type] * t;
}

/* ---------------------------------------------------------------------- */

void BondBeamPlastic::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);

  double **x = atom->x, **f = atom->f, **torque = atom->torque;
  tagint *tag = atom->tag;
  int **bondlist = neighbor->bondlist;
  const int nbondlist = neighbor->nbondlist;
  const int nlocal = atom->nlocal;
  const int newton_bond = force->newton_bond;
  double st[FS::NVMAX];
  const size_t bytes = sizeof(double) * fix_state->nv;
  Out o;

  for (int n = 0; n < nbondlist; n++) {
    const int type = bondlist[n][2];
    if (type <= 0) continue;
    int i1 = bondlist[n][0], i2 = bondlist[n][1];
    if (tag[i2] < tag[i1]) std::swap(i1, i2);

    const int m1 = (i1 < nlocal) ? fix_state->find_slot(i1, tag[i2]) : -1;
    const int m2 = (i2 < nlocal) ? fix_state->find_slot(i2, tag[i1]) : -1;
    if (m1 < 0 && m2 < 0)
      error->one(FLERR, "Bond style beam/plastic: bond {}-{} has no owner here", tag[i1], tag[i2]);
    memcpy(st, (m1 >= 0) ? fix_state->slot(i1, m1) : fix_state->slot(i2, m2), bytes);
    if (st[FS::FLAG] == 0.0) init_state(i1, i2, st);

    evaluate(type, i1, i2, st, o);

    if (m1 >= 0) memcpy(fix_state->slot(i1, m1), st, bytes);
    if (m2 >= 0) memcpy(fix_state->slot(i2, m2), st, bytes);

    if (newton_bond || i1 < nlocal) {
      for (int k = 0; k < 3; k++) {
        f[i1][k] += o.F[k];
        torque[i1][k] += o.T1[k];
      }
    }
    if (newton_bond || i2 < nlocal) {
      for (int k = 0; k < 3; k++) {
        f[i2][k] -= o.F[k];
        torque[i2][k] += o.T2[k];
      }
    }
    if (evflag)
      ev_tally_xyz(i1, i2, nlocal, newton_bond, o.energy, o.F[0], o.F[1], o.F[2],
                   x[i1][0] - x[i2][0], x[i1][1] - x[i2][1], x[i1][2] - x[i2][2]);

    if (st[FS::EPS] >= epsf[type]) {    // failure: this step's forces acted, none from now on
      double wp[3];
      plastic_work(type, st, wp);
      fix_state->break_bond(i1, i2, st, Lb[type], db[type], o.energy, wp);
      bondlist[n][2] = 0;
    }
  }
}

void BondBeamPlastic::plastic_work(int type, const double *st, double *w) const
{
  const double lv[3] = {Ny[type], Mp[type], Tp[type]}, pl[3] = {st[FS::UP], st[FS::THP], st[FS::PHP]};
  for (int k = 0; k < 3; k++) w[k] = (pl[k] != 0.0) ? lv[k] * pl[k] : 0.0;    // inf * 0
  if (fibre) {    // the fibres' work (axial and bending together) in the bending slot
    const Layout &ly = layout();
    const double A = section_area(db[type]), Y = Ny[type] / A;
    w[0] = w[1] = 0.0;
    for (int f = 0; f < FS::NFIB; f++)
      if (st[FS::FIB + FS::NFIB + f] != 0.0) w[1] += Y * ly.w[f] * A * Lb[type] * st[FS::FIB + FS::NFIB + f];
  }
}

/* ----------------------------------------------------------------------
   compute bond/local ... b1 .. b8: N (axial force, tension > 0), |V|, |M_b|, M_t, u_p,
   theta_p, phi_p, eps_p; returns the elastic energy (state not changed)
------------------------------------------------------------------------- */

double BondBeamPlastic::single(int type, double rsq, int i, int j, double &fforce)
{
  for (int k = 0; k < single_extra; k++) svector[k] = 0.0;
  fforce = 0.0;
  if (type <= 0 || !fix_state) return 0.0;
  tagint *tag = atom->tag;
  const int nlocal = atom->nlocal;
  int i1 = i, i2 = j;
  if (tag[i2] < tag[i1]) std::swap(i1, i2);
  const int m1 = (i1 < nlocal) ? fix_state->find_slot(i1, tag[i2]) : -1;
  const int m2 = (i2 < nlocal) ? fix_state->find_slot(i2, tag[i1]) : -1;
  if (m1 < 0 && m2 < 0) return 0.0;
  double st[FS::NVMAX];
  memcpy(st, (m1 >= 0) ? fix_state->slot(i1, m1) : fix_state->slot(i2, m2),
         sizeof(double) * fix_state->nv);
  if (st[FS::FLAG] == 0.0) return 0.0;
  Out o;
  evaluate(type, i1, i2, st, o);
  const double r = std::sqrt(rsq);
  fforce = (r > 0.0) ? o.N / r : 0.0;
  svector[0] = o.N;
  svector[1] = o.V;
  svector[2] = o.Mb;
  svector[3] = o.Mt;
  svector[4] = st[FS::UP];
  svector[5] = st[FS::THP];
  svector[6] = st[FS::PHP];
  svector[7] = st[FS::EPS];
  return o.energy;
}

/* ---------------------------------------------------------------------- */

void BondBeamPlastic::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  const int nt = atom->nbondtypes;
  for (double *a : {ka, ks, kb, kt, Ny, Mp, Tp, epsf, Lb, db}) fwrite(&a[1], sizeof(double), nt, fp);
}

void BondBeamPlastic::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  const int nt = atom->nbondtypes;
  for (double *a : {ka, ks, kb, kt, Ny, Mp, Tp, epsf, Lb, db}) {
    if (comm->me == 0) utils::sfread(FLERR, &a[1], sizeof(double), nt, fp, nullptr, error);
    MPI_Bcast(&a[1], nt, MPI_DOUBLE, 0, world);
  }
  for (int i = 1; i <= nt; i++) setflag[i] = 1;
}

void BondBeamPlastic::write_restart_settings(FILE *fp)
{
  fwrite(&log_every, sizeof(int), 1, fp);
  fwrite(&fibre, sizeof(int), 1, fp);
}

void BondBeamPlastic::read_restart_settings(FILE *fp)
{
  if (comm->me == 0) {
    utils::sfread(FLERR, &log_every, sizeof(int), 1, fp, nullptr, error);
    utils::sfread(FLERR, &fibre, sizeof(int), 1, fp, nullptr, error);
  }
  MPI_Bcast(&log_every, 1, MPI_INT, 0, world);
  MPI_Bcast(&fibre, 1, MPI_INT, 0, world);
}

double BondBeamPlastic::memory_usage()
{
  return Bond::memory_usage() + 11.0 * (atom->nbondtypes + 1) * sizeof(double);
}
