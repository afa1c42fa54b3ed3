// fix jns/dashpot: dashpots on the full relative velocity of every bonded pair,
//   F_i -= gamma (v_i - v_j),  F_j += gamma (v_i - v_j),
// i.e. the force -gamma (L (x) I_2) v of jns.matrices.damping_matrix on the bond network.
// Serial runs only: ghost partners are mapped to their owned copies.
// Built and loaded by jns.lammps_plugins (LAMMPS `plugin load`).

#include "atom.h"
#include "error.h"
#include "fix.h"
#include "neighbor.h"
#include "utils.h"

#include <cstring>

using namespace LAMMPS_NS;

namespace {

class FixJnsDashpot : public Fix {
 public:
  FixJnsDashpot(LAMMPS *lmp, int narg, char **arg) : Fix(lmp, narg, arg)
  {
    if (narg != 4) error->all(FLERR, "Illegal fix jns/dashpot command: fix ID group jns/dashpot gamma");
    gamma = utils::numeric(FLERR, arg[3], false, lmp);
    if (gamma < 0.0) error->all(FLERR, "fix jns/dashpot: gamma must be >= 0");
  }

  int setmask() override { return FixConst::POST_FORCE; }

  void setup(int vflag) override { post_force(vflag); }

  void post_force(int) override
  {
    double **v = atom->v;
    double **f = atom->f;
    tagint *tag = atom->tag;
    int *mask = atom->mask;
    int **bondlist = neighbor->bondlist;
    const int nbond = neighbor->nbondlist;
    for (int n = 0; n < nbond; n++) {
      const int i = atom->map(tag[bondlist[n][0]]);
      const int j = atom->map(tag[bondlist[n][1]]);
      const double dvx = gamma * (v[i][0] - v[j][0]);
      const double dvy = gamma * (v[i][1] - v[j][1]);
      if (mask[i] & groupbit) { f[i][0] -= dvx; f[i][1] -= dvy; }
      if (mask[j] & groupbit) { f[j][0] += dvx; f[j][1] += dvy; }
    }
  }

 private:
  double gamma;
};

Fix *creator(LAMMPS *lmp, int argc, char **argv) { return new FixJnsDashpot(lmp, argc, argv); }

// the plugin ABI of LAMMPS' lammpsplugin.h (not shipped with the PyPI wheel)
typedef void *(lammpsplugin_factory1)(LAMMPS *);
typedef void *(lammpsplugin_factory2)(LAMMPS *, int, char **);
struct lammpsplugin_t {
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
};
typedef void (*lammpsplugin_regfunc)(lammpsplugin_t *, void *);

}  // namespace

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  lammpsplugin_t plugin;
  plugin.version = JNS_LAMMPS_VERSION;
  plugin.style = "fix";
  plugin.name = "jns/dashpot";
  plugin.info = "jns: dashpots on the full relative velocity of bonded pairs";
  plugin.author = "jns";
  plugin.creator.v2 = (lammpsplugin_factory2 *) &creator;
  plugin.handle = handle;
  (*(lammpsplugin_regfunc) regfunc)(&plugin, lmp);
}
