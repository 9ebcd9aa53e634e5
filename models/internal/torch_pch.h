#pragma once
// Precompiled header of millimap_models: the torch API is large and slow to parse.
#include <torch/torch.h>
