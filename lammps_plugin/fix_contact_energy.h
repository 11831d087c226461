/* fix ID group contact/energy kn kt cn wallfix region [limit_damping]: the energy budget of the contacts of a
   bonded slug (docs/bond-mapping.md, section 10). Reads, never changes, the state: every step
   it takes each touching pair's forces from pair granular's single() (hooke, linear_history,
   no tangential dashpot) and each sphere's plate force from fix wall/gran/region's contacts
   array, and integrates the power that the normal dashpot and friction take out of the
   spheres; a ghost sphere's velocity, spin and force are its owner's (forward
   communication) before it reads them. Global vector (all summed over ranks):
     1 KE translation   2 KE rotation (spheres)   3 elastic energy of the live bonds
       (bond single(); these three evaluated when asked, so they are current between runs)
     4 E_n pairs   5 E_t pairs   6 E_n plate   7 E_t plate   (elastic, at the last step)
     8 dashpot work pairs   9 friction work pairs   10 dashpot work plate   11 friction plate
     12 1-3 plus 4-7 at the first run's setup   13 1-2 at the first run's setup */
#ifndef LMP_FIX_CONTACT_ENERGY_H
#define LMP_FIX_CONTACT_ENERGY_H

#include "fix.h"

#include <string>

namespace LAMMPS_NS {

class FixContactEnergy : public Fix {
 public:
  FixContactEnergy(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void end_of_step() override;
  double compute_vector(int) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;

  enum { NE = 4, ND = 4, NV = 13 };

 private:
  double kn, kt, cn;    // the contact law of the pairs (contact_law.in)
  int clip;
  std::string wall_id, region_id;
  class Fix *wall;
  class Region *plate;
  bool first, at_setup;
  double e_now[NE];     // E_n pairs, E_t pairs, E_n plate, E_t plate (this rank)
  double w[ND];         // dissipated work so far (this rank)
  double mech0, ke0;    // at the first setup (all ranks)

  void measure(double *e, double *p);    // energies and dissipated powers now (this rank)
  void pairs(double *e, double *p);
  void plate_contacts(double *e, double *p);
  void tangential(int i, int j, const double *n, double rsum, double factor, double *fs);
  double kinetic(int rot);
  double bond_energy();
};

}    // namespace LAMMPS_NS

#endif
