#include "kernel_gradient_correction.h"
#include "bodyfit_error.h"

namespace bodyfit
{
KernelGradientCorrection::KernelGradientCorrection(InnerRelation &inner, ContactRelation &contact, Real alpha)
    : FluidInteraction(inner, contact, "KernelGradientCorrection"), alpha_(alpha), volume_(particles_.volumes()),
      correction_(particles_.registerVariable<Matd>("KernelGradientCorrection", Matd::Identity()))
{
    if (!(alpha >= 0.0 && alpha <= 1.0))
        throw InputError("the kernel gradient correction's alpha must lie in [0, 1]");
}
} // namespace bodyfit
