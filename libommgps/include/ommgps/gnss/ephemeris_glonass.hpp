#pragma once
// GLONASS satellite position and clock: the broadcast PZ-90 state at tb integrated with
// 4th-order Runge-Kutta (GLONASS ICD 2008, A.3.1.2), with J2, Earth rotation terms and the
// broadcast lunisolar accelerations held constant. ALGORITHMS.md 7.2 [S].

#include "ommgps/gnss/ephemeris.hpp"
#include "ommgps/gnss/ephemeris_state.hpp"

namespace ommgps::gnss {

struct GlonassIntegration {
  double max_step_s = 60.0;  // s, RK4 step limit; 60 s keeps the error far below 1 mm [S]
};

EphemerisState glonassState(const GlonassEphemeris& eph, const GpsTime& t,
                            const GlonassIntegration& integration = {});

// -TauN + GammaN (t - tb), in the RINEX sign convention of GlonassEphemeris.
double glonassClock(const GlonassEphemeris& eph, const GpsTime& t);

}  // namespace ommgps::gnss
