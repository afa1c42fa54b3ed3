// bond_style jns/network gamma: the wave channel's contact network in one bond loop.
//
// Each bond (i, j) is a linear spring with energy K (r - r0)^2 (bond_coeff type K r0, as
// bond_style harmonic) plus a dashpot on the full relative velocity,
//   F_i -= gamma (v_i - v_j),  F_j += gamma (v_i - v_j),
// i.e. the force -gamma Gamma' v, Gamma' = L (x) I_dim. This loop mirrors the one definition of the
// dashpots, jns.matrices.damping_blocks (model "full", block I per contact), which the modes and
// the frequency-domain solver assemble; tests/test_wave_lammps.py checks the forces LAMMPS
// computes against -gamma jns.matrices.damping_matrix v. Ghost partners use their
// ghost velocities (comm_modify vel yes is required) and their forces return through LAMMPS'
// reverse communication, so it runs in parallel too. The energy is the springs' only; the
// virial is that of the spring forces (the dashpots' is left out).
// Two- and three-dimensional systems: the loop is compiled for each (2D: z untouched).
// Built and loaded by jns.lammps_session.load_plugin (LAMMPS `plugin load`).

#include "atom.h"
#include "bond.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neighbor.h"
#include "utils.h"

#include <cmath>

using namespace LAMMPS_NS;

namespace {

class BondJnsNetwork : public Bond {
 public:
  BondJnsNetwork(LAMMPS *lmp) : Bond(lmp), gamma(0.0), k(nullptr), r0(nullptr) {}

  ~BondJnsNetwork() override
  {
    if (allocated) {
      memory->destroy(setflag);
      memory->destroy(k);
      memory->destroy(r0);
    }
  }

  void settings(int narg, char **arg) override
  {
    if (narg != 1) error->all(FLERR, "Illegal bond_style jns/network command: bond_style jns/network gamma");
    gamma = utils::numeric(FLERR, arg[0], false, lmp);
    if (gamma < 0.0) error->all(FLERR, "bond_style jns/network: gamma must be >= 0");
  }

  void coeff(int narg, char **arg) override
  {
    if (narg != 3) error->all(FLERR, "Incorrect args for bond coefficients: bond_coeff type K r0");
    if (!allocated) allocate();
    int ilo, ihi;
    utils::bounds(FLERR, arg[0], 1, atom->nbondtypes, ilo, ihi, error);
    const double k_one = utils::numeric(FLERR, arg[1], false, lmp);
    const double r0_one = utils::numeric(FLERR, arg[2], false, lmp);
    int count = 0;
    for (int i = ilo; i <= ihi; i++) {
      k[i] = k_one;
      r0[i] = r0_one;
      setflag[i] = 1;
      count++;
    }
    if (count == 0) error->all(FLERR, "Incorrect args for bond coefficients");
  }

  void init_style() override
  {
    if (gamma > 0.0 && !comm->ghost_velocity)
      error->all(FLERR, "bond_style jns/network with gamma > 0 needs comm_modify vel yes");
  }

  void compute(int eflag, int vflag) override
  {
    ev_init(eflag, vflag);
    const bool damped = gamma > 0.0;
    if (domain->dimension == 3)
      damped ? loop<3, true>() : loop<3, false>();
    else
      damped ? loop<2, true>() : loop<2, false>();
  }

  // DIM the components (2: z positions and forces stay 0) and DAMPED compile-time switches, so
  // the undamped loop is the plain spring loop and the 2D one does the 2D arithmetic only
  template <int DIM, bool DAMPED> void loop()
  {
    double **x = atom->x;
    double **v = atom->v;
    double **f = atom->f;
    int **bondlist = neighbor->bondlist;
    const int nbondlist = neighbor->nbondlist;
    const int nlocal = atom->nlocal;
    const int newton_bond = force->newton_bond;

    for (int n = 0; n < nbondlist; n++) {
      const int i1 = bondlist[n][0];
      const int i2 = bondlist[n][1];
      const int type = bondlist[n][2];
      double del[3] = {x[i1][0] - x[i2][0], x[i1][1] - x[i2][1], 0.0};
      double rsq = del[0] * del[0] + del[1] * del[1];
      if (DIM == 3) {
        del[2] = x[i1][2] - x[i2][2];
        rsq += del[2] * del[2];
      }
      const double r = sqrt(rsq);
      const double dr = r - r0[type];
      const double rk = k[type] * dr;
      const double fbond = r > 0.0 ? -2.0 * rk / r : 0.0;
      double fb[DIM];
      for (int a = 0; a < DIM; a++) {
        fb[a] = del[a] * fbond;
        if (DAMPED) fb[a] -= gamma * (v[i1][a] - v[i2][a]);
      }
      if (newton_bond || i1 < nlocal)
        for (int a = 0; a < DIM; a++) f[i1][a] += fb[a];
      if (newton_bond || i2 < nlocal)
        for (int a = 0; a < DIM; a++) f[i2][a] -= fb[a];
      if (evflag) ev_tally(i1, i2, nlocal, newton_bond, rk * dr, fbond, del[0], del[1], del[2]);
    }
  }

  double equilibrium_distance(int i) override { return r0[i]; }

  void write_restart(FILE *) override { error->all(FLERR, "bond_style jns/network does not write restarts"); }
  void read_restart(FILE *) override { error->all(FLERR, "bond_style jns/network does not read restarts"); }

  double single(int type, double rsq, int, int, double &fforce) override
  {
    const double r = sqrt(rsq);
    const double dr = r - r0[type];
    const double rk = k[type] * dr;
    fforce = r > 0.0 ? -2.0 * rk / r : 0.0;
    return rk * dr;
  }

 private:
  double gamma;
  double *k;
  double *r0;

  void allocate()
  {
    allocated = 1;
    const int n = atom->nbondtypes + 1;
    memory->create(k, n, "bond:k");
    memory->create(r0, n, "bond:r0");
    memory->create(setflag, n, "bond:setflag");
    for (int i = 1; i < n; i++) setflag[i] = 0;
  }
};

Bond *creator(LAMMPS *lmp) { return new BondJnsNetwork(lmp); }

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
  plugin.style = "bond";
  plugin.name = "jns/network";
  plugin.info = "jns: linear springs and full-relative-velocity dashpots on bonds";
  plugin.author = "jns";
  plugin.creator.v1 = (lammpsplugin_factory1 *) &creator;
  plugin.handle = handle;
  (*(lammpsplugin_regfunc) regfunc)(&plugin, lmp);
}
