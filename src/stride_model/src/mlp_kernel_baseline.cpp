// Prediction kernel for the baseline instruction set of the build.
#define STRIDE_MODEL_KERNEL_NAME predictBaseline
#include "mlp_kernel_impl.h"
