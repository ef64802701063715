#pragma once
// RTKLIB's rnx2rtkp as the peer of the benchmarks: single point positioning with the models
// OMMGPS uses, all set explicitly (L1, 15 deg mask, broadcast ionosphere, Saastamoinen, RAIM
// off unless asked), so that neither tool runs on a default of its own.

#include <filesystem>
#include <string>
#include <vector>

#include "child_process.hpp"

namespace ommgps::bench {

// rnx2rtkp's navsys bit mask of a system list such as "G" or "G,R,E,C,J".
int rtklibNavsys(const std::string& systems);

// Runs rnx2rtkp's SPP of obs with navs for `systems`, solutions (xyz, GPST) to `pos`; its
// configuration file and log go to `work`, named after `name`. raim: RTKLIB's RAIM-FDE
// (pos1-raimfde=on), its single-satellite exclusion beside `ommgps spp --raim`.
Process runRnx2rtkpSpp(const std::filesystem::path& obs,
                       const std::vector<std::filesystem::path>& navs, const std::string& systems,
                       const std::filesystem::path& pos, const std::filesystem::path& work,
                       const std::string& name, bool raim = false);

}  // namespace ommgps::bench
