// Must not compile: registration stands on data, not on the synthetic world.
#include "shr/synthetic/detector_model.h"
