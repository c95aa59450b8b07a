#include "ExpectationMaximization.h"
