// sph: weakly compressible SPH for free-surface flows on PETSc.
//   mpiexec -n 4 sph -options_file cases/dam_break.opts -log_view
#include "sph/sim.h"
#include "sph/log.h"

static const char help[] = "sph: 3D weakly compressible SPH for free-surface flows (DMSwarm, DMDA, PetscSF, TS).\n"
                           "With no options it runs a small dam break; -options_file cases/<case>.opts runs a case.\n\n";

// A misspelt option would otherwise be ignored silently: every option must have been read
// by the time the case is set up (-sph_check_options false turns this off).
static PetscErrorCode CheckUnusedOptions(MPI_Comm comm)
{
  PetscInt  n, bad = 0;
  char    **names, **values;
  PetscBool check = PETSC_TRUE;

  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, NULL, "Options checking", NULL);
  PetscCall(PetscOptionsBool("-sph_check_options", "Stop on options that nothing read (misspelt or unknown)", NULL, check, &check, NULL));
  PetscOptionsEnd();
  if (!check) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(PetscOptionsLeftGet(NULL, &n, &names, &values));
  for (PetscInt i = 0; i < n; i++) {
    PetscBool later;
    // PETSc itself reads these only when the program ends.
    PetscCall(PetscStrInList(names[i], "options_left,log_view,log_summary,malloc_dump,memory_view,objects_dump", ',', &later));
    if (later) continue;
    PetscCall(PetscPrintf(comm, "unknown option -%s%s%s\n", names[i], values[i] ? " " : "", values[i] ? values[i] : ""));
    bad++;
  }
  PetscCall(PetscOptionsLeftRestore(NULL, &n, &names, &values));
  PetscCheck(!bad, comm, PETSC_ERR_ARG_WRONG, "%" PetscInt_FMT " unknown or unused option(s), listed above: check their spelling (sph -help lists every option)", bad);
  PetscFunctionReturn(PETSC_SUCCESS);
}

int main(int argc, char **argv)
{
  Sim       sim;
  PetscBool help_only;

  PetscCall(PetscInitialize(&argc, &argv, NULL, help));
  PetscCall(SphLogRegister());
  PetscCall(SimCreate(PETSC_COMM_WORLD, &sim));
  PetscCall(CheckUnusedOptions(PETSC_COMM_WORLD));
  PetscCall(PetscOptionsHasHelp(NULL, &help_only));
  if (help_only) { // -help lists the options; it does not run the case
    PetscCall(SimDestroy(&sim));
    PetscCall(PetscFinalize());
    return 0;
  }
  PetscCall(GeometryView(&sim.geo, PETSC_VIEWER_STDOUT_WORLD));
  PetscCall(PhysicsView(&sim.ph, sim.geo.dp, sim.geo.Hmax, PETSC_VIEWER_STDOUT_WORLD));
  PetscCall(BodyForceView(&sim.bf, PETSC_VIEWER_STDOUT_WORLD));
  PetscCall(InOutView(&sim.io, PETSC_VIEWER_STDOUT_WORLD));
  PetscCall(DomainView(&sim.dom, PETSC_VIEWER_STDOUT_WORLD));
  PetscCall(MonitorInstallSignalHandlers());
  PetscCall(SimRun(&sim));
  PetscCall(SimDestroy(&sim));
  PetscCall(PetscFinalize());
  return 0;
}
