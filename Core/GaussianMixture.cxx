#include "GaussianMixture.h"
