/* Per-bond state of bond style beam/plastic, stored per atom and per bond slot so that it
   travels with the atoms (sorting, migration, restart). Created by the bond style; not meant
   to be given in an input script. See docs/bond-mapping.md, section 8. */
#ifndef LMP_FIX_BEAM_PLASTIC_STATE_H
#define LMP_FIX_BEAM_PLASTIC_STATE_H

#include "fix.h"

#include <utility>
#include <vector>

namespace LAMMPS_NS {

class FixBeamPlasticState : public Fix {
 public:
  // values kept per bond slot
  enum {
    FLAG = 0,      // 0: not yet initialised (set at the bond's first evaluation), 1: live
    R0 = 1,        // reference length at creation
    A1 = 2,        // bond axis at creation in the frame of the lower-tag sphere (3)
    A2 = 5,        // bond axis at creation in the frame of the higher-tag sphere (3)
    QC = 8,        // stress-free relative orientation q1^-1 q2 (plastic rotation included) (4)
    UP = 12,       // plastic stretch u_p
    THP = 13,      // accumulated plastic bending rotation theta_p
    PHP = 14,      // accumulated plastic twist phi_p
    EPS = 15,      // plastic strain eps_p at the last evaluation
    NV0 = 16,      // values of the hinge reading; the fibre reading adds 2 per fibre:
    FIB = 16,      //   plastic strain of each fibre, then each one's equivalent plastic strain
    NFIB = 97,     // fibres of the circular section (bond_beam_plastic.cpp)
    NVMAX = NV0 + 2 * NFIB
  };
  static constexpr int NLOG = 8;    // columns of the broken-bond log

  FixBeamPlasticState(class LAMMPS *, int, char **);
  ~FixBeamPlasticState() override;
  int setmask() override;
  void init() override;
  void setup_pre_exchange() override;
  void pre_exchange() override;
  void setup_pre_force(int) override;
  void pre_force(int) override;
  void end_of_step() override;
  double compute_scalar() override;
  double compute_vector(int) override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  double memory_usage() override;

  double *slot(int i, int m) { return state[i] + m * nv; }
  int nv;    // values per bond slot: NV0 (hinge) or NVMAX (fibre)
  int find_slot(int i, tagint partner) const;
  // a connector failed: drop it from both spheres' bond lists (where owned), log it once,
  // and let the pair style see the two spheres again
  void break_bond(int i1, int i2, const double *st, double L, double d, double energy,
                  const double *work);

 private:
  int nslot;          // bond slots per atom (atom->bond_per_atom at creation)
  double **state;     // [atom][nslot * NV]
  bigint nbroken_local;    // bonds this rank logged as broken (all time)
  double eps_broken_max;   // largest eps_p among them
  double e_released;       // their elastic energy when they broke (sum)
  double w_broken[3];      // their plastic work per mode (tension, bending, twist)
  std::vector<double> pending;    // log rows since the last output
  int nmax_local;
  std::vector<std::pair<tagint, tagint>> new_broken, broken_since_exchange;
  void remove_slot(int i, int m);
  double live_plastic_work(int mode);
};

}    // namespace LAMMPS_NS

#endif
