/* Registration of the beam/plastic plugin: `plugin load beam_plastic.so` adds
   bond_style beam/plastic and its internal fix BEAM/PLASTIC/STATE. */
#include "bond_beam_plastic.h"
#include "fix_beam_plastic_state.h"
#include "fix_contact_energy.h"
#include "lammps.h"

// the wheel does not ship lammpsplugin.h; this is the descriptor of the LAMMPS manual's
// "Writing plugins" page (PLUGIN package, lammpsplugin_t)
extern "C" {
typedef void *(lammpsplugin_factory1)(void *);
typedef void *(lammpsplugin_factory2)(void *, int, char **);
typedef struct {
  const char *version;
  const char *style;
  const char *name;
  const char *info;
  const char *author;
  union {
    lammpsplugin_factory1 *v1;
    lammpsplugin_factory2 *v2;
  } creator;
  void *handle;
} lammpsplugin_t;
typedef void (*lammpsplugin_regfunc)(lammpsplugin_t *, void *);
void lammpsplugin_init(void *, void *, void *);
}

using namespace LAMMPS_NS;

static Bond *beam_plastic_creator(LAMMPS *lmp)
{
  return new BondBeamPlastic(lmp);
}

static Fix *beam_plastic_state_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixBeamPlasticState(lmp, argc, argv);
}

static Fix *contact_energy_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixContactEnergy(lmp, argc, argv);
}

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  auto register_plugin = (lammpsplugin_regfunc) regfunc;
  lammpsplugin_t plugin;

  plugin.version = "22 Jul 2025";
  plugin.style = "bond";
  plugin.name = "beam/plastic";
  plugin.info = "elastic-perfectly plastic beam connector (total-form rotations, eps_f failure)";
  plugin.author = "DEM validation study";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &beam_plastic_creator;
  plugin.handle = handle;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "fix";
  plugin.name = "BEAM/PLASTIC/STATE";
  plugin.info = "per-bond state of bond style beam/plastic (internal)";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &beam_plastic_state_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.name = "contact/energy";
  plugin.info = "energy budget of granular contacts and bonds (reads the state, changes nothing)";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &contact_energy_creator;
  (*register_plugin)(&plugin, lmp);
}
