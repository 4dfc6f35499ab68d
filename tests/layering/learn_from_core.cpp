// Must not compile: shr_core does not give its users libtorch's stage.
#include "shr/learn/policy_training.h"
