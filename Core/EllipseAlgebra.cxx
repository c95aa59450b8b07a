#include "EllipseAlgebra.h"
