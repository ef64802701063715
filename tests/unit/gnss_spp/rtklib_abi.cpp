#include "rtklib_abi.hpp"

// librtklib's progress callbacks: nothing to show in a test.
extern "C" {
int showmsg(const char*, ...) {
  return 0;
}
void settspan(ommgps::test::rtklib::gtime_t, ommgps::test::rtklib::gtime_t) {}
void settime(ommgps::test::rtklib::gtime_t) {}
}
