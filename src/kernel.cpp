#include "sph/kernel.h"

const char *const KernelTypes[] = {"cubic", "wendland", "quintic", "KernelType", "KERNEL_", NULL};

PetscErrorCode KernelSetUp(Kernel *k, KernelType type, PetscReal h)
{
  PetscFunctionBeginUser;
  PetscCheck(h > 0, PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "smoothing length h = %g must be positive", (double)h);
  k->type  = type;
  k->h     = h;
  k->inv_h = 1.0 / h;
  switch (type) {
  case KERNEL_CUBIC:
    k->support = 2.0 * h;
    k->sigma   = 1.0 / (PETSC_PI * h * h * h);
    break;
  case KERNEL_WENDLAND:
    k->support = 2.0 * h;
    k->sigma   = 21.0 / (16.0 * PETSC_PI * h * h * h);
    break;
  case KERNEL_QUINTIC:
    k->support = 3.0 * h;
    k->sigma   = 1.0 / (120.0 * PETSC_PI * h * h * h);
    break;
  default:
    SETERRQ(PETSC_COMM_SELF, PETSC_ERR_ARG_OUTOFRANGE, "unknown kernel type %d", (int)type);
  }
  k->support2 = k->support * k->support;
  k->cF       = k->sigma * k->inv_h * k->inv_h;
  PetscFunctionReturn(PETSC_SUCCESS);
}
