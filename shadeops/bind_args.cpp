#include "bind_args.h"

namespace sheen {

std::vector<const BuiltinParam*> bind_arguments(const BuiltinSignature& sig, size_t nargs) {
    std::vector<const BuiltinParam*> out(nargs, nullptr);
    size_t i = 0;
    for (const BuiltinParam& p : sig.params) {
        if (i >= nargs) break;
        if (p.kind == ParamKind::Single || p.kind == ParamKind::AnyType) {
            out[i++] = &p;
            continue;
        }
        for (; i < nargs; ++i) out[i] = &p;
    }
    return out;
}

}  // namespace sheen
