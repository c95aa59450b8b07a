#include "PerceptualColors.h"
