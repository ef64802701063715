// Compiled against the engine module's include folder by the layering test, which expects
// it to fail: the estimators know no file formats.
#include "ommgps/engine/paper/ommgps_engine.hpp"
#include "ommgps/io/match_output.hpp"
