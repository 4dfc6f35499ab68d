// Compiles: a stage's own headers and those below it are there (the other two's control).
#include "shr/data/sample.h"
#include "shr/registration/refinement.h"
