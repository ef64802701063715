// Compiled against the gnss module's include folder by the layering test, which expects it
// to fail: the GNSS code takes its aids from its caller and never sees the route.
#include "ommgps/geo/route.hpp"
#include "ommgps/gnss/spp_solver.hpp"
