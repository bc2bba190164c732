// Common subexpressions, within straight-line regions: an op that repeats an
// earlier one with the same inputs (none written since) and a result of the
// same type becomes a copy of the earlier result, which copy propagation
// then removes.
#include "code_edit.h"
#include "optimize.h"

#include <map>

namespace sheen {

namespace {

struct Key {
    std::string op;
    std::vector<int> inputs;
    TypeDesc result;
    bool operator<(const Key& o) const {
        if (op != o.op) return op < o.op;
        if (inputs != o.inputs) return inputs < o.inputs;
        return std::pair(result.base, result.arraylen) < std::pair(o.result.base, o.result.arraylen);
    }
};

}  // namespace

bool eliminate_common_subexpressions(ShaderObject& obj) {
    std::vector<uint8_t> start = region_starts(obj);
    std::map<Key, int> available;  // -> the symbol holding the result
    bool changed = false;
    for (size_t pc = 0; pc < obj.code.size(); ++pc) {
        if (start[pc]) available.clear();
        Instruction& ins = obj.code[pc];
        OpTraits traits = op_traits(obj, ins);
        bool candidate = traits.repeatable && traits.whole_write && ins.op != "assign" &&
                         obj.symbols[size_t(ins.args[0])].type.arraylen == 0;
        Key key;
        if (candidate) {
            key = Key{ins.op, {ins.args.begin() + 1, ins.args.end()}, obj.symbols[size_t(ins.args[0])].type};
            auto it = available.find(key);
            if (it != available.end() && it->second != ins.args[0] &&
                !(obj.symbols[size_t(it->second)].storage == Storage::Varying &&
                  obj.symbols[size_t(ins.args[0])].storage == Storage::Uniform)) {
                ins.op = "assign";
                ins.args = {ins.args[0], it->second};
                ins.written = 1u;
                changed = true;
            }
        }
        // What this instruction writes invalidates the entries that read it or hold it.
        for (size_t i = 0; i < ins.args.size(); ++i) {
            if (!ins.writes(i)) continue;
            int w = ins.args[i];
            for (auto it = available.begin(); it != available.end();) {
                bool stale = it->second == w;
                for (int in : it->first.inputs) stale = stale || in == w;
                it = stale ? available.erase(it) : std::next(it);
            }
        }
        if (candidate && ins.op != "assign") {
            bool self_input = false;
            for (int in : key.inputs) self_input = self_input || in == ins.args[0];
            if (!self_input) available.emplace(std::move(key), ins.args[0]);
        }
    }
    return changed;
}

}  // namespace sheen
