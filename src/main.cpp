// sph: weakly compressible SPH for free-surface flows on PETSc.
//   mpiexec -n 4 sph -options_file cases/dam_break.opts -log_view
#include "sph/sim.h"
#include "sph/log.h"

static const char help[] = "sph: 3D weakly compressible SPH for free-surface flows (DMSwarm, DMDA, PetscSF, TS).\n"
                           "With no options it runs a small dam break; -options_file cases/<case>.opts runs a case.\n\n";

int main(int argc, char **argv)
{
  Sim sim;

  PetscCall(PetscInitialize(&argc, &argv, NULL, help));
  PetscCall(SphLogRegister());
  PetscCall(SimCreate(PETSC_COMM_WORLD, &sim));
  PetscCall(GeometryView(&sim.geo, PETSC_VIEWER_STDOUT_WORLD));
  PetscCall(PhysicsView(&sim.ph, PETSC_VIEWER_STDOUT_WORLD));
  PetscCall(DomainView(&sim.dom, PETSC_VIEWER_STDOUT_WORLD));
  PetscCall(SimRun(&sim));
  PetscCall(SimDestroy(&sim));
  PetscCall(PetscFinalize());
  return 0;
}
