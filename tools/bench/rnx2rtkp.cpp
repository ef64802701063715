#include "rnx2rtkp.hpp"

#include <fstream>

namespace ommgps::bench {
namespace fs = std::filesystem;

int rtklibNavsys(const std::string& systems) {
  int mask = 0;
  for (char c : systems) {
    mask |= c == 'G' ? 1 : c == 'R' ? 4 : c == 'E' ? 8 : c == 'J' ? 16 : c == 'C' ? 32 : 0;
  }
  return mask;
}

namespace {

fs::path rtklibConfig(const fs::path& work, const std::string& systems, bool raim) {
  const fs::path conf = work / ("rnx2rtkp_" + std::to_string(rtklibNavsys(systems)) +
                                (raim ? "_raim" : "") + ".conf");
  std::ofstream(conf) << "pos1-posmode=single\npos1-frequency=l1\npos1-elmask=15\n"
                         "pos1-ionoopt=brdc\npos1-tropopt=saas\npos1-navsys="
                      << rtklibNavsys(systems) << "\npos1-raimfde=" << (raim ? "on" : "off")
                      << "\nout-solformat=xyz\nout-timesys=gpst\n"
                         "out-timeform=hms\nout-timendec=3\nout-outhead=on\nout-outvel=on\n";
  return conf;
}

}  // namespace

Process runRnx2rtkpSpp(const fs::path& obs, const std::vector<fs::path>& navs,
                       const std::string& systems, const fs::path& pos, const fs::path& work,
                       const std::string& name, bool raim) {
  std::vector<std::string> argv = {"rnx2rtkp",  "-k", rtklibConfig(work, systems, raim).string(),
                                   "-p",        "0",  "-m",
                                   "15",        "-o", pos.string(),
                                   obs.string()};
  for (const auto& n : navs) argv.push_back(n.string());
  return runChild(argv, work / (name + ".rnx2rtkp.log"));
}

}  // namespace ommgps::bench
