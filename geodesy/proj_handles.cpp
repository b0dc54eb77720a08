#include "geodesy/proj_handles.h"

namespace nf::geodesy::detail {

ContextHandle newContext() {
    ContextHandle context(proj_context_create());
    if (context) proj_log_level(context.get(), PJ_LOG_NONE);
    return context;
}

std::string lastError(PJ_CONTEXT* context) {
    const int code = proj_context_errno(context);
    if (code == 0) return {};
    const char* text = proj_context_errno_string(context, code);
    return text ? std::string(text) : std::string("PROJ error ") + std::to_string(code);
}

}  // namespace nf::geodesy::detail
