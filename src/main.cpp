// sph: weakly compressible SPH for free-surface flows on PETSc.
//   mpiexec -n 4 sph -options_file cases/dam_break.opts -log_view
#include "sph/sim.h"
#include "sph/errors.h"
#include "sph/log.h"
#include <string>
#if defined(__GLIBC__)
  #include <malloc.h>
#endif

static const char help[] = "sph: 3D weakly compressible SPH for free-surface flows (DMSwarm, DMDA, PetscSF, TS).\n"
                           "With no options it runs a small dam break; -options_file cases/<case>.opts runs a case.\n"
                           "A mistake in the input stops the run with one line, sph: error: ...; -sph_debug shows PETSc's traceback.\n\n";

// A misspelt option would otherwise be ignored silently: every option must have been read
// by the time the case is set up (-sph_check_options false turns this off).
static PetscErrorCode CheckUnusedOptions(MPI_Comm comm)
{
  PetscInt    n, bad = 0;
  char      **names, **values;
  PetscBool   check = PETSC_TRUE, debug = PETSC_FALSE;
  std::string list;

  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, NULL, "Options checking", NULL);
  PetscCall(PetscOptionsBool("-sph_check_options", "Stop on options that nothing read (misspelt or unknown)", NULL, check, &check, NULL));
  PetscCall(PetscOptionsBool("-sph_debug", "On an error in the input, PETSc's full traceback instead of one line", NULL, debug, &debug, NULL));
  PetscOptionsEnd();
  if (!check) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(PetscOptionsLeftGet(NULL, &n, &names, &values));
  for (PetscInt i = 0; i < n; i++) {
    PetscBool later;
    // PETSc itself reads these only when the program ends.
    PetscCall(PetscStrInList(names[i], "options_left,log_view,log_summary,malloc_dump,memory_view,objects_dump", ',', &later));
    if (later) continue;
    list += std::string(bad ? ", -" : "-") + names[i] + (values[i] ? std::string(" ") + values[i] : "");
    bad++;
  }
  PetscCall(PetscOptionsLeftRestore(NULL, &n, &names, &values));
  PetscCheck(!bad, comm, SPH_ERR_INPUT, "unknown option%s %s: check the spelling (sph -help lists every option)", bad > 1 ? "s" : "", list.c_str());
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscErrorCode Run(void)
{
  Sim       sim;
  PetscBool help_only;

  PetscFunctionBeginUser;
  PetscCall(ErrorsSetUp());
  PetscCall(SphLogRegister());
  PetscCall(SimCreate(PETSC_COMM_WORLD, &sim));
  PetscCall(CheckUnusedOptions(PETSC_COMM_WORLD));
  PetscCall(PetscOptionsHasHelp(NULL, &help_only));
  if (!help_only) { // -help lists the options; it does not run the case
    PetscCall(SimView(&sim));
    PetscCall(MonitorInstallSignalHandlers());
    PetscCall(SimRun(&sim));
  }
  PetscCall(SimDestroy(&sim));
  PetscFunctionReturn(PETSC_SUCCESS);
}

// Debian's SuperLU_DIST, which PETSc links, sets glibc's malloc at load time to never map
// large blocks and never trim the heap (mallopt M_MMAP_MAX 0, M_TRIM_THRESHOLD -1). Every
// particle array then comes from the heap, and what the first rebuild frees (the particles
// made on a rank and sent on, the migration's buffers) stays resident in fragments: 8 % of
// the peak on 4 ranks at 3.7e6 particles. glibc's defaults: blocks of 128 kB and more are
// mapped and given back when freed.
static void MallocDefaults(void)
{
#if defined(__GLIBC__)
  mallopt(M_MMAP_MAX, 65536);
  mallopt(M_TRIM_THRESHOLD, 128 * 1024);
#endif
}

int main(int argc, char **argv)
{
  MallocDefaults();
  if (ErrorsCheckOptionsFiles(argc, argv)) return 1;
  PetscCall(PetscInitialize(&argc, &argv, NULL, help));
  const int status = ErrorsExitStatus(Run());
  if (status > 1) return status; // an internal error: PETSc's traceback said where
  PetscCall(PetscFinalize());
  return status;
}
