// Prediction kernel compiled with -mavx2 -mfma (see CMakeLists.txt); used only on CPUs that
// have both (selectPredictKernel()).
#define STRIDE_MODEL_KERNEL_NAME predictAvx2Fma
#include "mlp_kernel_impl.h"
