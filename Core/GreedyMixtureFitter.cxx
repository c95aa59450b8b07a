#include "GreedyMixtureFitter.h"
