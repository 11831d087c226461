/* bond_style beam/plastic: the paper's connector (one elastic-perfectly plastic beam between
   two spheres, failing at a plastic strain eps_f), with its four springs derived from one
   elastic energy of the two spheres' positions and orientations (total form), so that an
   elastic connector conserves energy at any rotation. See docs/bond-mapping.md, section 8. */
#ifndef LMP_BOND_BEAM_PLASTIC_H
#define LMP_BOND_BEAM_PLASTIC_H

#include "bond.h"

namespace LAMMPS_NS {

class FixBeamPlasticState;

class BondBeamPlastic : public Bond {
 public:
  BondBeamPlastic(class LAMMPS *);
  ~BondBeamPlastic() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double equilibrium_distance(int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  double single(int, double, int, int, double &) override;
  // the plastic work a connector of this type with state st has done, per mode (tension,
  // bending, twist): N_y u_p, M_p theta_p, T_p phi_p (perfectly plastic: the yield level
  // times the accumulated plastic part)
  void plastic_work(int type, const double *st, double *w) const;
  double memory_usage() override;

  struct Out {
    double F[3];     // force on the lower-tag sphere (minus it on the other)
    double T1[3];    // torque on the lower-tag sphere
    double T2[3];    // torque on the higher-tag sphere
    double energy;   // elastic energy
    double N;        // axial force (tension > 0)
    double V;        // shear force magnitude
    double Mb;       // bending moment magnitude
    double Mt;       // twisting moment (signed)
  };

 protected:
  double *ka, *ks, *kb, *kt, *Ny, *Mp, *Tp, *epsf, *Lb, *db;
  int log_every;
  int fibre;    // yield reading: 0 hinge per mode (default), 1 fibres of the section
  FixBeamPlasticState *fix_state;

  void allocate();
  void ensure_fix();
  void init_state(int i1, int i2, double *st);
  // forces, torques and energy of one connector; updates st (plastic parts) in place
  void evaluate(int type, int i1, int i2, double *st, Out &o);
  // the fibre reading: axial force and bending moment (body-1 frame) of the section at axial
  // stretch sbar and bending rotation b; updates the fibres' plastic strains in st; returns
  // the fibres' elastic energy
  double fibres(int type, double sbar, const double *a1, const double *b, double *st, double &N,
                double *M) const;
};

}    // namespace LAMMPS_NS

#endif
