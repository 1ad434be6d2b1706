// Prediction kernel compiled for AVX-512 (F, DQ, VL, BW) with 512-bit vectors (see
// CMakeLists.txt); used only on CPUs that have it (selectPredictKernel()).
#define STRIDE_MODEL_KERNEL_NAME predictAvx512
#include "mlp_kernel_impl.h"
