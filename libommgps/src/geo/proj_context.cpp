#include "proj_context.hpp"

#include <sstream>

#include "ommgps/core/input_error.hpp"

namespace ommgps::geo::detail {
namespace {
std::vector<std::string> defaultSearchPaths() {
  std::vector<std::string> paths;
  std::istringstream in(proj_info().searchpath ? proj_info().searchpath : "");
  for (std::string p; std::getline(in, p, ':');) {
    if (!p.empty()) paths.push_back(p);
  }
  return paths;
}

// Long WKT/PROJJSON texts would drown the message: name the CRS by its first characters.
std::string shortName(const std::string& text) {
  return text.size() <= 60 ? text : text.substr(0, 57) + "...";
}
}  // namespace

ContextPtr makeContext(const std::vector<std::string>& extra_paths) {
  ContextPtr ctx(proj_context_create());
  proj_log_level(ctx.get(), PJ_LOG_NONE);  // failures reach the caller as exceptions instead
  if (!extra_paths.empty()) {
    std::vector<std::string> all = extra_paths;
    for (const auto& p : defaultSearchPaths()) all.push_back(p);
    std::vector<const char*> c_paths;
    for (const auto& p : all) c_paths.push_back(p.c_str());
    proj_context_set_search_paths(ctx.get(), static_cast<int>(c_paths.size()), c_paths.data());
  }
  return ctx;
}

std::string lastError(PJ_CONTEXT* ctx) {
  const int err = proj_context_errno(ctx);
  const char* text = err ? proj_context_errno_string(ctx, err) : nullptr;
  return text ? text : "unknown PROJ error";
}

PjPtr createCrs(PJ_CONTEXT* ctx, const std::string& text) {
  PjPtr crs(proj_create(ctx, text.c_str()));
  if (!crs)
    throw InputError("CRS '" + shortName(text) + "'", "PROJ cannot read it: " + lastError(ctx));
  if (!proj_is_crs(crs.get())) {
    throw InputError("CRS '" + shortName(text) + "'", "is a coordinate operation, not a CRS");
  }
  return crs;
}

std::string wkt(PJ_CONTEXT* ctx, const PJ* obj) {
  const char* text = proj_as_wkt(ctx, obj, PJ_WKT2_2019, nullptr);
  return text ? text : "";
}

}  // namespace ommgps::geo::detail
