#pragma once
// Precompiled header of millimap_models, which the models tests reuse: the torch API is large
// and slow to parse.
#include <torch/torch.h>
