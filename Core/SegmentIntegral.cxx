#include "SegmentIntegral.h"
