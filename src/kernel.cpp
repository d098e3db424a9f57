#include "sph/kernel.h"

const char *const KernelTypes[] = {"cubic", "KernelType", "KERNEL_", NULL};

PetscErrorCode KernelSetUp(Kernel *k, KernelType type, PetscReal h)
{
  PetscFunctionBeginUser;
  PetscCheck(h > 0, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "smoothing length h = %g must be positive", (double)h);
  k->type     = type;
  k->h        = h;
  k->inv_h    = 1.0 / h;
  k->support  = 2.0 * h;
  k->support2 = k->support * k->support;
  k->sigma    = 1.0 / (PETSC_PI * h * h * h);
  PetscFunctionReturn(PETSC_SUCCESS);
}
