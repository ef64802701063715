#pragma once
// Private to geo: owning handles for PROJ objects and the context setup every geo object
// shares (its own context, extra grid folders first, errors turned into messages).

#include <proj.h>

#include <memory>
#include <string>
#include <vector>

namespace ommgps::geo::detail {

struct ContextDeleter {
  void operator()(PJ_CONTEXT* c) const { proj_context_destroy(c); }
};
struct PjDeleter {
  void operator()(PJ* p) const { proj_destroy(p); }
};
using ContextPtr = std::unique_ptr<PJ_CONTEXT, ContextDeleter>;
using PjPtr = std::unique_ptr<PJ, PjDeleter>;

// A fresh context searching `extra_paths` before PROJ's default resource folders.
ContextPtr makeContext(const std::vector<std::string>& extra_paths);
std::string lastError(PJ_CONTEXT* ctx);
// A CRS from any text PROJ reads; InputError("CRS '<text>'", ...) if PROJ does not know it.
PjPtr createCrs(PJ_CONTEXT* ctx, const std::string& text);
std::string wkt(PJ_CONTEXT* ctx, const PJ* obj);

}  // namespace ommgps::geo::detail
