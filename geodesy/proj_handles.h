// Owning handles for PROJ's C objects, so that no path (error or not) leaks a context or a PJ.
// Private to geodesy/: nothing outside it sees a PROJ type.
#pragma once

#include <proj.h>

#include <memory>
#include <string>

namespace nf::geodesy::detail {

struct ContextDeleter {
    void operator()(PJ_CONTEXT* context) const { proj_context_destroy(context); }
};
struct PjDeleter {
    void operator()(PJ* pj) const { proj_destroy(pj); }
};

using ContextHandle = std::unique_ptr<PJ_CONTEXT, ContextDeleter>;
using PjHandle = std::unique_ptr<PJ, PjDeleter>;

/// A fresh context that reports errors only through its errno (PROJ's default logger writes
/// them to stderr, where a GUI user never sees them and a CLI user sees them twice).
ContextHandle newContext();

/// What PROJ says about the last error on the context ("" when it has none).
std::string lastError(PJ_CONTEXT* context);

}  // namespace nf::geodesy::detail
