/* fix contact/energy (see fix_contact_energy.h).

   Per contact, with n the unit normal towards sphere i, delta the overlap, ddelta its rate
   (-(v_i - v_j).n), F_n the total normal force on i (pair single(): fforce r) and f_s its
   tangential force: the elastic energies are k_n delta^2 / 2 and |f_s|^2 / (2 k_t) (the
   linear_history spring with no tangential dashpot is f_s = -k_t xi, also when it slides);
   the power the dashpot takes out is (F_n - k_n delta) ddelta, F_n being k_n delta + c ddelta
   (damping velocity; cut at zero with limit_damping) for a pair (single() gives only the
   spring's part) and the plate's measured force along n; the tangential force's power on the two spheres is
   f_s.[(v_i - v_j) - (d_i w_i + d_j w_j) x n] with pair granular's lever arms
   (d = r - delta/2 for a pair, d = r for a wall), and friction's work is minus its time
   integral less the change in tangential spring energy. The plate: fix wall/gran/region's
   per-sphere force (contacts array, columns 2-4), the normal from the region's closest
   surface point. */
#include "fix_contact_energy.h"

#include "atom.h"
#include "beam_math.h"
#include "bond.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "modify.h"
#include "neigh_list.h"
#include "pair.h"
#include "region.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;
using BeamMath::cross;
using BeamMath::dot;

FixContactEnergy::FixContactEnergy(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), wall(nullptr), plate(nullptr), first(true), at_setup(false), mech0(0.0),
    ke0(0.0)
{
  if (narg != 8 && narg != 9)
    error->all(FLERR, "fix contact/energy: ID group contact/energy kn kt cn wallfix region "
               "[limit_damping]");
  kn = utils::numeric(FLERR, arg[3], false, lmp);
  kt = utils::numeric(FLERR, arg[4], false, lmp);
  cn = utils::numeric(FLERR, arg[5], false, lmp);
  if (!(kn > 0.0) || !(kt > 0.0) || cn < 0.0)
    error->all(FLERR, "fix contact/energy: needs kn > 0, kt > 0, cn >= 0");
  wall_id = arg[6];
  region_id = arg[7];
  clip = 0;
  if (narg == 9) {
    if (strcmp(arg[8], "limit_damping") != 0)
      error->all(FLERR, "fix contact/energy: unknown keyword {} (only limit_damping)", arg[8]);
    clip = 1;
  }
  vector_flag = 1;
  size_vector = NV;
  extvector = 0;
  global_freq = 1;
  nevery = 1;
  comm_forward = 9;    // a ghost sphere's v, omega and f: its owner's, now
  for (int k = 0; k < NE; k++) e_now[k] = 0.0;
  for (int k = 0; k < ND; k++) w[k] = 0.0;
}

int FixContactEnergy::setmask()
{
  return END_OF_STEP;
}

void FixContactEnergy::init()
{
  if (!atom->radius_flag || !atom->omega_flag || !atom->rmass_flag)
    error->all(FLERR, "fix contact/energy needs finite-size spheres (radius, omega, rmass)");
  if (!force->pair || !force->pair->single_enable || force->pair->single_extra < 3)
    error->all(FLERR, "fix contact/energy needs pair granular (its single())");
  wall = modify->get_fix_by_id(wall_id);
  if (!wall || !wall->peratom_flag || wall->size_peratom_cols < 4)
    error->all(FLERR, "fix contact/energy: {} is not a fix wall/gran/region with contacts", wall_id);
  plate = domain->get_region_by_id(region_id);
  if (!plate) error->all(FLERR, "fix contact/energy: no region {}", region_id);
}

// the state the first run starts from; later runs only refresh the powers (same state)
void FixContactEnergy::setup(int)
{
  double e[NE], p[ND];
  at_setup = true;    // the setup's forces used the current (full-step) velocities
  measure(e, p);
  at_setup = false;
  for (int k = 0; k < NE; k++) e_now[k] = e[k];
  if (first) {
    double es = e[0] + e[1] + e[2] + e[3], all = 0.0;
    MPI_Allreduce(&es, &all, 1, MPI_DOUBLE, MPI_SUM, world);
    ke0 = kinetic(0) + kinetic(1);
    mech0 = ke0 + bond_energy() + all;
    first = false;
  }
}

// velocity Verlet: a force F_k computed at step k does the work dt/4 F_k.(v_k-1/2 + 2 v_k +
// v_k+1/2) = dt F_k.v_k + O(dt^3), so a rectangle rule with the full-step velocity
void FixContactEnergy::end_of_step()
{
  const double dt = update->dt;
  double e[NE], p[ND];
  measure(e, p);
  for (int k = 0; k < ND; k++) w[k] += dt * p[k];
  w[1] -= e[1] - e_now[1];    // friction: the work less what its springs now hold
  w[3] -= e[3] - e_now[3];
  for (int k = 0; k < NE; k++) e_now[k] = e[k];
}

void FixContactEnergy::measure(double *e, double *p)
{
  // the ghosts' velocities are the step's first half kick's and their forces partial sums:
  // the owners' current values (the pairs of a ghost sphere need them)
  comm->forward_comm(this);
  for (int k = 0; k < NE; k++) e[k] = 0.0;
  for (int k = 0; k < ND; k++) p[k] = 0.0;
  pairs(e, p);
  plate_contacts(e + 2, p + 2);
}

void FixContactEnergy::pairs(double *e, double *p)
{
  Pair *pair = force->pair;
  NeighList *list = pair->list;
  if (!list) return;
  double **x = atom->x, **v = atom->v, **f = atom->f, **om = atom->omega, *rad = atom->radius;
  double *m = atom->rmass;
  const double *special = force->special_lj, hdt = 0.5 * update->dt;
  const int nlocal = atom->nlocal;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      int j = jlist[jj];
      double factor = special[j >> SBBITS & 3];
      j &= NEIGHMASK;
      if (factor == 0.0) continue;
      if (j >= nlocal && !force->newton_pair) factor *= 0.5;    // also on the ghost's rank
      const double d[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
      const double rsq = dot(d, d), rsum = rad[i] + rad[j];
      if (rsq >= rsum * rsum) continue;
      const double r = std::sqrt(rsq), delta = rsum - r;
      const double n[3] = {d[0] / r, d[1] / r, d[2] / r};
      const double vr[3] = {v[i][0] - v[j][0], v[i][1] - v[j][1], v[i][2] - v[j][2]};
      double fs[3];
      tangential(i, j, n, rsum, factor, fs);
      const double ddelta = -dot(vr, n);
      const double di = rad[i] - 0.5 * delta, dj = rad[j] - 0.5 * delta;
      const double wsum[3] = {di * om[i][0] + dj * om[j][0], di * om[i][1] + dj * om[j][1],
                              di * om[i][2] + dj * om[j][2]};
      double wxn[3];
      cross(wsum, n, wxn);
      const double vt[3] = {vr[0] - wxn[0], vr[1] - wxn[1], vr[2] - wxn[2]};
      e[0] += factor * 0.5 * kn * delta * delta;
      e[1] += factor * dot(fs, fs) / (2.0 * kt);
      // the dashpot acted with the half-step velocities (v - dt f / 2m: this step's kick undone)
      double vh[3];
      for (int k = 0; k < 3; k++) vh[k] = vr[k] - hdt * (f[i][k] / m[i] - f[j][k] / m[j]);
      double Fn = kn * delta - cn * dot(vh, n);
      if (clip && Fn < 0.0) Fn = 0.0;
      p[0] += factor * (Fn - kn * delta) * ddelta;
      p[1] -= factor * dot(fs, vt);
    }
  }
}

// the tangential force pair granular applied to i this step, read with its single(), which
// must not write: with history_update off it still rescales the stored spring when |f_s|
// exceeds mu F_n, and it would evaluate F_n with the full-step velocities (the force used
// the half-step ones), so a sliding contact's spring would be shortened. single() is given
// the velocities the step's force used (half-step; at a run's setup, the current ones) and
// an overlap 1e-9 (r_i + r_j) deeper, so that its Coulomb limit exceeds the one the force
// was cut at by k_n times that; then they are restored (the run is bit for bit the run
// without this fix: tests/test_plugin.py, tests/test_hand_runs.py)
void FixContactEnergy::tangential(int i, int j, const double *n, double rsum, double factor,
                                  double *fs)
{
  double **x = atom->x, **v = atom->v, **f = atom->f, *m = atom->rmass;
  const double hdt = at_setup ? 0.0 : 0.5 * update->dt, eps = 1e-9 * rsum;
  double xs[3], vis[3], vjs[3], fforce = 0.0;
  for (int k = 0; k < 3; k++) {
    xs[k] = x[i][k];
    vis[k] = v[i][k];
    vjs[k] = v[j][k];
    x[i][k] -= eps * n[k];
    v[i][k] -= hdt * f[i][k] / m[i];
    v[j][k] -= hdt * f[j][k] / m[j];
  }
  Pair *pair = force->pair;
  const double rsq = (x[i][0] - x[j][0]) * (x[i][0] - x[j][0]) +
      (x[i][1] - x[j][1]) * (x[i][1] - x[j][1]) + (x[i][2] - x[j][2]) * (x[i][2] - x[j][2]);
  pair->single(i, j, atom->type[i], atom->type[j], rsq, 1.0, factor, fforce);
  for (int k = 0; k < 3; k++) {
    fs[k] = pair->svector[k];
    x[i][k] = xs[k];
    v[i][k] = vis[k];
    v[j][k] = vjs[k];
  }
}

void FixContactEnergy::plate_contacts(double *e, double *p)
{
  double **x = atom->x, **v = atom->v, **om = atom->omega, *rad = atom->radius;
  double **wf = wall->array_atom;
  if (!wf) return;
  plate->prematch();
  for (int i = 0; i < atom->nlocal; i++) {
    // touching (also when limit_damping has cut its force to zero); one closest point. A
    // sphere farther than its radius from the region's bounding box cannot touch it
    if (plate->bboxflag && (x[i][2] - rad[i] > plate->extent_zhi ||
                            x[i][2] + rad[i] < plate->extent_zlo ||
                            x[i][0] - rad[i] > plate->extent_xhi ||
                            x[i][0] + rad[i] < plate->extent_xlo ||
                            x[i][1] - rad[i] > plate->extent_yhi ||
                            x[i][1] + rad[i] < plate->extent_ylo)) continue;
    if (plate->surface(x[i][0], x[i][1], x[i][2], rad[i]) != 1) continue;
    const double F[3] = {wf[i][1], wf[i][2], wf[i][3]};
    const Region::Contact &c = plate->contact[0];
    const double n[3] = {c.delx / c.r, c.dely / c.r, c.delz / c.r};
    const double delta = rad[i] - c.r, Fn = dot(F, n);
    const double fs[3] = {F[0] - Fn * n[0], F[1] - Fn * n[1], F[2] - Fn * n[2]};
    const double ddelta = -dot(v[i], n);
    const double wi[3] = {rad[i] * om[i][0], rad[i] * om[i][1], rad[i] * om[i][2]};
    double wxn[3];
    cross(wi, n, wxn);
    const double vt[3] = {v[i][0] - wxn[0], v[i][1] - wxn[1], v[i][2] - wxn[2]};
    e[0] += 0.5 * kn * delta * delta;
    e[1] += dot(fs, fs) / (2.0 * kt);
    p[0] += (Fn - kn * delta) * ddelta;
    p[1] -= dot(fs, vt);
  }
}

double FixContactEnergy::kinetic(int rot)
{
  double **v = atom->v, **om = atom->omega, *m = atom->rmass, *rad = atom->radius, s = 0.0;
  for (int i = 0; i < atom->nlocal; i++)
    s += rot ? 0.2 * m[i] * rad[i] * rad[i] * dot(om[i], om[i]) : 0.5 * m[i] * dot(v[i], v[i]);
  double all = 0.0;
  MPI_Allreduce(&s, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

// each bond once, from the atoms' own bond lists (valid between runs, after delete_atoms,
// when neighbor's bond list is stale): the lower tag counts a bond of two owned spheres, a
// bond with a ghost sphere counts half on each of the two ranks
double FixContactEnergy::bond_energy()
{
  double s = 0.0;
  Bond *bond = force->bond;
  if (bond && atom->num_bond) {
    double **x = atom->x;
    tagint *tag = atom->tag;
    const int nlocal = atom->nlocal;
    for (int i = 0; i < nlocal; i++)
      for (int m = 0; m < atom->num_bond[i]; m++) {
        const int type = atom->bond_type[i][m];
        const tagint partner = atom->bond_atom[i][m];
        if (type <= 0) continue;
        const int j = atom->map(partner);
        if (j < 0) continue;
        const double wgt = (j < nlocal) ? (tag[i] < partner ? 1.0 : 0.0) : 0.5;
        if (wgt == 0.0) continue;
        const double d[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
        double fforce = 0.0;
        s += wgt * bond->single(type, dot(d, d), i, j, fforce);
      }
  }
  double all = 0.0;
  MPI_Allreduce(&s, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

int FixContactEnergy::pack_forward_comm(int n, int *list, double *buf, int, int *)
{
  double **v = atom->v, **om = atom->omega, **f = atom->f;
  int m = 0;
  for (int k = 0; k < n; k++) {
    const int i = list[k];
    for (int c = 0; c < 3; c++) buf[m++] = v[i][c];
    for (int c = 0; c < 3; c++) buf[m++] = om[i][c];
    for (int c = 0; c < 3; c++) buf[m++] = f[i][c];
  }
  return m;
}

void FixContactEnergy::unpack_forward_comm(int n, int first, double *buf)
{
  double **v = atom->v, **om = atom->omega, **f = atom->f;
  int m = 0;
  for (int i = first; i < first + n; i++) {
    for (int c = 0; c < 3; c++) v[i][c] = buf[m++];
    for (int c = 0; c < 3; c++) om[i][c] = buf[m++];
    for (int c = 0; c < 3; c++) f[i][c] = buf[m++];
  }
}

double FixContactEnergy::compute_vector(int n)
{
  if (n == 0) return kinetic(0);
  if (n == 1) return kinetic(1);
  if (n == 2) return bond_energy();
  if (n == 11) return mech0;
  if (n == 12) return ke0;
  double mine = (n < 7) ? e_now[n - 3] : w[n - 7], all = 0.0;
  MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}
