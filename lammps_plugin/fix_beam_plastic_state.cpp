/* Per-bond state of bond style beam/plastic (see fix_beam_plastic_state.h). */
#include "fix_beam_plastic_state.h"

#include "atom.h"
#include "bond_beam_plastic.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "pair.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

FixBeamPlasticState::FixBeamPlasticState(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), state(nullptr), nbroken_local(0), eps_broken_max(0.0), e_released(0.0), nmax_local(0)
{
  w_broken[0] = w_broken[1] = w_broken[2] = 0.0;
  if (narg != 4 && narg != 5)
    error->all(FLERR, "Illegal fix BEAM/PLASTIC/STATE command (made by bond style beam/plastic)");
  nevery = utils::inumeric(FLERR, arg[3], false, lmp);
  nv = (narg == 5) ? utils::inumeric(FLERR, arg[4], false, lmp) : NV0;
  if (nv != NV0 && nv != NVMAX) error->all(FLERR, "fix BEAM/PLASTIC/STATE: values per slot {} or {}", (int) NV0, (int) NVMAX);
  if (nevery <= 0) error->all(FLERR, "fix BEAM/PLASTIC/STATE: the log interval must be > 0");
  nslot = atom->bond_per_atom;
  if (nslot <= 0) error->all(FLERR, "Bond style beam/plastic needs atoms with bonds (bond/per/atom > 0)");

  restart_global = 1;
  restart_peratom = 1;
  create_attribute = 1;
  maxexchange = nslot * nv;
  scalar_flag = 1;
  extscalar = 0;
  vector_flag = 1;
  size_vector = 14;
  extvector = 0;
  global_freq = 1;
  local_flag = 1;
  size_local_rows = 0;
  size_local_cols = NLOG;
  local_freq = nevery;
  array_local = nullptr;

  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nlocal; i++) set_arrays(i);
}

FixBeamPlasticState::~FixBeamPlasticState()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(state);
  memory->destroy(array_local);
}

int FixBeamPlasticState::setmask()
{
  return PRE_EXCHANGE | PRE_FORCE | END_OF_STEP;
}

void FixBeamPlasticState::init()
{
  if (atom->bond_per_atom != nslot)
    error->all(FLERR,
               "Bond style beam/plastic: bond slots per atom changed from {} to {} after its "
               "state was created; define all bonds before the bond style",
               nslot, atom->bond_per_atom);
}

/* ---------------------------------------------------------------------- */

int FixBeamPlasticState::find_slot(int i, tagint partner) const
{
  const int n = atom->num_bond[i];
  for (int m = 0; m < n; m++)
    if (atom->bond_atom[i][m] == partner) return m;
  return -1;
}

void FixBeamPlasticState::remove_slot(int i, int m)
{
  int *num_bond = atom->num_bond;
  const int last = num_bond[i] - 1;
  atom->bond_type[i][m] = atom->bond_type[i][last];
  atom->bond_atom[i][m] = atom->bond_atom[i][last];
  if (m != last) memcpy(slot(i, m), slot(i, last), nv * sizeof(double));
  memset(slot(i, last), 0, nv * sizeof(double));
  atom->bond_type[i][last] = 0;
  num_bond[i]--;
}

void FixBeamPlasticState::break_bond(int i1, int i2, const double *st, double L, double d,
                                     double energy, const double *work)
{
  const int nlocal = atom->nlocal;
  tagint *tag = atom->tag;
  const tagint t1 = tag[i1], t2 = tag[i2];

  // every rank that owns one of the spheres computed the bond and reached the same verdict;
  // the rank owning the lower tag logs it
  if (i1 < nlocal) {
    nbroken_local++;
    if (st[EPS] > eps_broken_max) eps_broken_max = st[EPS];
    e_released += energy;
    for (int k = 0; k < 3; k++) w_broken[k] += work[k];
    const double row[NLOG] = {(double) t1,
                              (double) t2,
                              (double) update->ntimestep,
                              st[UP] / L,
                              st[THP],
                              st[PHP],
                              st[EPS],
                              energy};
    pending.insert(pending.end(), row, row + NLOG);
  }
  for (int k = 0; k < 2; k++) {
    const int i = k ? i2 : i1;
    if (i >= nlocal) continue;
    const int m = find_slot(i, k ? t1 : t2);
    if (m >= 0) remove_slot(i, m);
  }
  // a connector replaced its spheres' contact (special lj 0): give it back
  if (force->special_lj[1] == 0.0) {
    new_broken.emplace_back(t1, t2);
    broken_since_exchange.emplace_back(t1, t2);
  }
}

/* ----------------------------------------------------------------------
   special lists of the broken pairs (before the next neighbor build), as LAMMPS'
   fix UPDATE_SPECIAL_BONDS does for the BPM bond styles
------------------------------------------------------------------------- */

void FixBeamPlasticState::setup_pre_exchange()
{
  pre_exchange();
}

void FixBeamPlasticState::pre_exchange()
{
  const int nlocal = atom->nlocal;
  int **nspecial = atom->nspecial;
  tagint **special = atom->special;
  for (auto const &pr : broken_since_exchange) {
    for (int k = 0; k < 2; k++) {
      const tagint me = k ? pr.second : pr.first, other = k ? pr.first : pr.second;
      const int i = atom->map(me);
      if (i < 0 || i >= nlocal) continue;
      tagint *sl = special[i];
      const int n1 = nspecial[i][0], n3 = nspecial[i][2];
      int m = 0;
      while (m < n1 && sl[m] != other) m++;
      if (m == n1) continue;    // already gone
      for (; m < n3 - 1; m++) sl[m] = sl[m + 1];
      nspecial[i][0]--;
      nspecial[i][1]--;
      nspecial[i][2]--;
    }
  }
  broken_since_exchange.clear();
}

void FixBeamPlasticState::setup_pre_force(int vflag)
{
  pre_force(vflag);
}

// the current neighbor list: clear the special bits of the broken pairs
void FixBeamPlasticState::pre_force(int)
{
  if (new_broken.empty()) return;
  NeighList *list = force->pair ? force->pair->list : nullptr;
  if (!list || !list->numneigh) {
    new_broken.clear();
    return;
  }
  const int nlocal = atom->nlocal;
  tagint *tag = atom->tag;
  for (auto const &pr : new_broken) {
    for (int k = 0; k < 2; k++) {
      const tagint me = k ? pr.second : pr.first, other = k ? pr.first : pr.second;
      const int i = atom->map(me);
      if (i < 0 || i >= nlocal) continue;
      int *jlist = list->firstneigh[i];
      const int jnum = list->numneigh[i];
      for (int jj = 0; jj < jnum; jj++) {
        const int j = jlist[jj] & SPECIALMASK;
        if (tag[j] == other) jlist[jj] = j;
      }
    }
  }
  new_broken.clear();
}

/* ----------------------------------------------------------------------
   the broken-bond log (dump local f_ID[1..8]): the rows since the last output
------------------------------------------------------------------------- */

void FixBeamPlasticState::end_of_step()
{
  if (update->ntimestep % nevery) return;
  const int n = (int) (pending.size() / NLOG);
  if (n > nmax_local) {
    nmax_local = n;
    memory->destroy(array_local);
    memory->create(array_local, nmax_local, NLOG, "beam/plastic:log");
  }
  for (int r = 0; r < n; r++)
    for (int c = 0; c < NLOG; c++) array_local[r][c] = pending[r * NLOG + c];
  size_local_rows = n;
  pending.clear();
}

// the live bonds' plastic work in one mode, each bond once (from its lower tag's owner)
double FixBeamPlasticState::live_plastic_work(int mode)
{
  auto bond = dynamic_cast<BondBeamPlastic *>(force->bond);
  double s = 0.0, all = 0.0, w[3];
  tagint *tag = atom->tag;
  if (bond)
    for (int i = 0; i < atom->nlocal; i++)
      for (int m = 0; m < atom->num_bond[i]; m++) {
        if (atom->bond_atom[i][m] < tag[i]) continue;
        const double *st = slot(i, m);
        if (st[FLAG] == 0.0 || atom->bond_type[i][m] <= 0) continue;
        bond->plastic_work(atom->bond_type[i][m], st, w);
        s += w[mode];
      }
  MPI_Allreduce(&s, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

double FixBeamPlasticState::compute_scalar()
{
  double mine = (double) nbroken_local, all = 0.0;
  MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

// 1 broken bonds, 2 live bonds with a state, 3 their largest eps_p, 4-6 their sums of u_p,
// theta_p, phi_p, 7 the largest eps_p a bond had when it broke, 8 the elastic energy the
// broken bonds held when they broke (their sum), 9-11 the live bonds' plastic work per mode
// (tension, bending, twist), 12-14 the broken bonds' (all evaluated when asked)
double FixBeamPlasticState::compute_vector(int n)
{
  if (n == 0) return compute_scalar();
  if (n == 7 || n >= 11) {
    double mine = (n == 7) ? e_released : w_broken[n - 11], all;
    MPI_Allreduce(&mine, &all, 1, MPI_DOUBLE, MPI_SUM, world);
    return all;
  }
  if (n >= 8) return live_plastic_work(n - 8);
  if (n == 6) {
    double all;
    MPI_Allreduce(&eps_broken_max, &all, 1, MPI_DOUBLE, MPI_MAX, world);
    return all;
  }
  double sums[4] = {0.0, 0.0, 0.0, 0.0}, all[4], emax = 0.0, emax_all;
  tagint *tag = atom->tag;
  for (int i = 0; i < atom->nlocal; i++)
    for (int m = 0; m < atom->num_bond[i]; m++) {
      if (atom->bond_atom[i][m] < tag[i]) continue;    // each bond once (newton bond off)
      const double *s = slot(i, m);
      if (s[FLAG] == 0.0) continue;
      sums[0] += 1.0;
      sums[1] += s[UP];
      sums[2] += s[THP];
      sums[3] += s[PHP];
      if (s[EPS] > emax) emax = s[EPS];
    }
  MPI_Allreduce(sums, all, 4, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(&emax, &emax_all, 1, MPI_DOUBLE, MPI_MAX, world);
  if (n == 1) return all[0];
  if (n == 2) return emax_all;
  return all[n - 2];
}

/* ----------------------------------------------------------------------
   per-atom storage
------------------------------------------------------------------------- */

void FixBeamPlasticState::grow_arrays(int nmax)
{
  memory->grow(state, nmax, nslot * nv, "beam/plastic:state");
}

void FixBeamPlasticState::copy_arrays(int i, int j, int)
{
  memcpy(state[j], state[i], sizeof(double) * nslot * nv);
}

void FixBeamPlasticState::set_arrays(int i)
{
  memset(state[i], 0, sizeof(double) * nslot * nv);
}

int FixBeamPlasticState::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < nslot * nv; k++) buf[k] = state[i][k];
  return nslot * nv;
}

int FixBeamPlasticState::unpack_exchange(int nlocal, double *buf)
{
  for (int k = 0; k < nslot * nv; k++) state[nlocal][k] = buf[k];
  return nslot * nv;
}

int FixBeamPlasticState::pack_restart(int i, double *buf)
{
  buf[0] = nslot * nv + 1;
  for (int k = 0; k < nslot * nv; k++) buf[k + 1] = state[i][k];
  return nslot * nv + 1;
}

void FixBeamPlasticState::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  const int n = static_cast<int>(extra[nlocal][m]) - 1;
  m++;
  if (n != nslot * nv)
    error->one(FLERR, "Bond style beam/plastic: the restart file's bond slots per atom differ");
  for (int k = 0; k < n; k++) state[nlocal][k] = extra[nlocal][m++];
}

int FixBeamPlasticState::size_restart(int)
{
  return nslot * nv + 1;
}

int FixBeamPlasticState::maxsize_restart()
{
  return nslot * nv + 1;
}

void FixBeamPlasticState::write_restart(FILE *fp)
{
  double list[7] = {compute_scalar(), (double) nslot, compute_vector(6), compute_vector(7),
                    compute_vector(11), compute_vector(12), compute_vector(13)};
  if (comm->me == 0) {
    int size = 7 * sizeof(double);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), 7, fp);
  }
}

void FixBeamPlasticState::restart(char *buf)
{
  auto list = (double *) buf;
  if ((int) list[1] != nslot)
    error->all(FLERR, "Bond style beam/plastic: the restart file's bond slots per atom differ");
  // the totals so far are carried by rank 0
  nbroken_local = (comm->me == 0) ? (bigint) list[0] : 0;
  eps_broken_max = (comm->me == 0) ? list[2] : 0.0;
  e_released = (comm->me == 0) ? list[3] : 0.0;
  for (int k = 0; k < 3; k++) w_broken[k] = (comm->me == 0) ? list[4 + k] : 0.0;
}

double FixBeamPlasticState::memory_usage()
{
  return (double) atom->nmax * nslot * nv * sizeof(double) + pending.size() * sizeof(double);
}
