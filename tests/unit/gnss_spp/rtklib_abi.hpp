#pragma once
// The few RTKLIB 2.4.3 b34 functions the cross-check tests call, loaded with dlopen from
// Debian's librtklib (which ships no header). The struct declarations are written here
// from rtklib.h of that version, field by field for what precedes the fields used; the
// tests check them on real records (sane orbits for every record) before trusting them.

#include <dlfcn.h>

#include <cstdlib>
#include <ctime>
#include <string>

#include "ommgps/core/gps_time.hpp"

namespace ommgps::test::rtklib {

struct gtime_t {
  time_t time;  // s since 1970-01-01 in the scale of the value (GPST here)
  double sec;
};

struct eph_t {
  int sat, iode, iodc, sva, svh, week, code, flag;
  gtime_t toe, toc, ttr;
  double A, e, i0, OMG0, omg, M0, deln, OMGd, idot;
  double crc, crs, cuc, cus, cic, cis;
  double toes, fit, f0, f1, f2;
  double tgd[6];
  double Adot, ndot;
};

struct geph_t {
  int sat, iode, frq, svh, sva, age;
  gtime_t toe, tof;
  double pos[3], vel[3], acc[3];
  double taun, gamn, dtaun;
};

// The head of nav_t up to the two pointers used; the rest is opaque storage.
struct nav_head_t {
  int n, nmax, ng, ngmax, ns, nsmax, ne, nemax, nc, ncmax, na, namax, nt, ntmax;
  eph_t* eph;
  geph_t* geph;
};

}  // namespace ommgps::test::rtklib

// librtklib leaves these progress callbacks to the application (rnx2rtkp defines them);
// the test executable exports them (ENABLE_EXPORTS) so that dlopen can resolve them.
// Defined in rtklib_abi.cpp.
extern "C" {
int showmsg(const char* format, ...);
void settspan(ommgps::test::rtklib::gtime_t ts, ommgps::test::rtklib::gtime_t te);
void settime(ommgps::test::rtklib::gtime_t t);
}

namespace ommgps::test::rtklib {

constexpr long kUnixToGps = 315964800;  // 1980-01-06 in time_t seconds

inline gtime_t toRtk(const GpsTime& t) {
  return {static_cast<time_t>(t.wholeSeconds() + kUnixToGps), t.fraction()};
}
inline GpsTime fromRtk(const gtime_t& t) {
  return GpsTime(static_cast<int64_t>(t.time) - kUnixToGps, t.sec);
}

class Library {
 public:
  Library() : handle_(dlopen("/usr/lib/libRTKLib.so", RTLD_NOW | RTLD_LOCAL)) {
    if (!handle_) {
      const char* e = dlerror();
      error_ = e ? e : "dlopen failed";
      return;
    }
    load(eph2pos, "eph2pos");
    load(geph2pos, "geph2pos");
    load(ionmodel, "ionmodel");
    load(tropmodel, "tropmodel");
    load(readrnx, "readrnx");
    load(freenav, "freenav");
    load(satsys, "satsys");
    load(satno, "satno");
  }
  ~Library() {
    if (handle_) dlclose(handle_);
  }
  // Why the library is unusable, for the skip message.
  std::string why() const { return handle_ ? "symbol missing" : error_; }
  bool ok() const {
    return handle_ && eph2pos && geph2pos && ionmodel && tropmodel && readrnx && freenav && satsys;
  }

  void (*eph2pos)(gtime_t, const eph_t*, double*, double*, double*) = nullptr;
  void (*geph2pos)(gtime_t, const geph_t*, double*, double*, double*) = nullptr;
  double (*ionmodel)(gtime_t, const double*, const double*, const double*) = nullptr;
  double (*tropmodel)(gtime_t, const double*, const double*, double) = nullptr;
  int (*readrnx)(const char*, int, const char*, void*, void*, void*) = nullptr;
  void (*freenav)(void*, int) = nullptr;
  int (*satsys)(int, int*) = nullptr;
  int (*satno)(int, int) = nullptr;

 private:
  template <typename F>
  void load(F& f, const char* name) {
    f = reinterpret_cast<F>(dlsym(handle_, name));
  }
  void* handle_;
  std::string error_;
};

// A navigation file read by RTKLIB's own reader; nav_t's full size is far below 64 MB.
class Navigation {
 public:
  Navigation(const Library& lib, const std::string& path)
      : lib_(lib),
        nav_(std::calloc(1, kNavBytes)),
        obs_(std::calloc(1, 4096)),
        sta_(std::calloc(1, 1 << 16)) {
    ok_ = lib_.readrnx(path.c_str(), 1, "", obs_, nav_, sta_) > 0;
  }
  ~Navigation() {
    lib_.freenav(nav_, 0xFF);
    std::free(nav_);
    std::free(obs_);
    std::free(sta_);
  }
  Navigation(const Navigation&) = delete;
  Navigation& operator=(const Navigation&) = delete;
  bool ok() const { return ok_; }
  const nav_head_t& head() const { return *static_cast<const nav_head_t*>(nav_); }

 private:
  static constexpr std::size_t kNavBytes = 64u << 20;
  const Library& lib_;
  void *nav_, *obs_, *sta_;
  bool ok_ = false;
};

}  // namespace ommgps::test::rtklib
