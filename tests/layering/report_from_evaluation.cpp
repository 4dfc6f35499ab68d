// Must not compile: evaluation is below report, so the plots are not on its include path.
#include "shr/report/plot.h"
