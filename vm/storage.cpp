#include "storage.h"

#include "registry.h"

#include <string_view>

namespace sheen {

namespace {

class VaryingPropagation {
public:
    VaryingPropagation(ShaderObject& obj, const std::vector<uint8_t>& inferred, const std::vector<int>& home)
        : obj_(obj), inferred_(inferred), home_(home) {}

    void run() {
        while (mark(0, obj_.code.size(), false)) {
        }
    }

private:
    ShaderObject& obj_;
    const std::vector<uint8_t>& inferred_;
    const std::vector<int>& home_;  // empty: no symbol has one
    // The constructs around the instruction being marked, outermost first:
    // where each begins, and whether it makes its body's control varying.
    std::vector<std::pair<int, bool>> constructs_;

    // Whether the control around an instruction is varying for `sym`.
    bool varying_control_for(int sym, bool varying_control) const {
        int home = home_.empty() ? kNoHome : home_[size_t(sym)];
        if (home == kNoHome) return varying_control;
        size_t k = 0;
        while (k < constructs_.size() && constructs_[k].first != home) ++k;
        if (k == constructs_.size()) return varying_control;
        bool inside = false;
        for (++k; k < constructs_.size(); ++k) inside |= constructs_[k].second;
        return inside;
    }

    bool is_varying(int sym) const { return obj_.symbols[size_t(sym)].storage == Storage::Varying; }

    // An exit under a varying condition leaves the rest of the block to fewer points.
    bool exits_early(size_t begin, size_t end, std::string_view op) const {
        for (size_t i = begin; i < end; ++i) {
            const Instruction& ins = obj_.code[i];
            if (ins.op != "if" || !is_varying(ins.args[0])) continue;
            for (size_t k = i + 1; k < size_t(ins.jump[1]); ++k)
                if (obj_.code[k].op == op || (op == "break" && obj_.code[k].op == "continue")) return true;
        }
        return false;
    }

    // One pass over [begin, end); returns whether anything changed.
    bool mark(size_t begin, size_t end, bool varying_control) {
        bool changed = false;
        for (size_t pc = begin; pc < end;) {
            const Instruction& ins = obj_.code[pc];
            // A construct's body, whose control is varying when `own` is or
            // the control around the construct is.
            auto sub = [&](size_t b, size_t e, bool own) {
                constructs_.emplace_back(int(pc), own);
                changed |= mark(b, e, varying_control || own);
                constructs_.pop_back();
            };
            if (!ins.op.control()) {
                changed |= mark_results(ins, varying_control);
                ++pc;
            } else if (ins.op == "if") {
                bool v = is_varying(ins.args[0]);
                sub(pc + 1, size_t(ins.jump[0]), v);
                sub(size_t(ins.jump[0]), size_t(ins.jump[1]), v);
                pc = size_t(ins.jump[1]);
            } else if (ins.op == "loop") {
                bool v = is_varying(ins.args[0]) || exits_early(pc + 1, size_t(ins.jump[3]), "break");
                sub(pc + 1, size_t(ins.jump[3]), v);
                pc = size_t(ins.jump[3]);
            } else if (ins.op == "functioncall") {
                bool v = exits_early(pc + 1, size_t(ins.jump[0]), "return");
                sub(pc + 1, size_t(ins.jump[0]), v);
                pc = size_t(ins.jump[0]);
            } else if (ins.op == "illuminance" || ins.op == "illuminate" || ins.op == "solar" || ins.op == "gather") {
                // The body runs for the points each light (or ray) reaches.
                size_t stop = size_t(ins.op == "gather" ? ins.jump[1] : ins.jump[0]);
                sub(pc + 1, stop, true);
                pc = stop;
            } else {
                ++pc;  // break, continue, return
            }
        }
        return changed;
    }

    // pop() gives the last element of the array it shortens (a written
    // operand): its result is varying when the array is.
    static bool reads_written(const Instruction& ins, size_t i) { return i == 1 && ins.op == "pop"; }
    // An instruction that reads a varying value, or runs under varying
    // control, makes its inferred results varying.
    bool mark_results(const Instruction& ins, bool varying_control) {
        bool varying_input = false;
        bool uniform_result = ins.op.builtin_flags() & kUniformResult;  // arraylength, capacity
        for (size_t i = 0; i < ins.args.size() && !varying_input && !uniform_result; ++i)
            if ((!ins.writes(i) || reads_written(ins, i)) && is_varying(ins.args[i])) varying_input = true;
        bool changed = false;
        for (size_t i = 0; i < ins.args.size(); ++i) {
            Symbol& sym = obj_.symbols[size_t(ins.args[i])];
            if (!ins.writes(i) || !inferred_[size_t(ins.args[i])] || sym.storage != Storage::Uniform) continue;
            if (varying_input || varying_control_for(ins.args[i], varying_control)) {
                sym.storage = Storage::Varying;
                changed = true;
            }
        }
        return changed;
    }
};

}  // namespace

void propagate_varying(ShaderObject& obj, const std::vector<uint8_t>& inferred, const std::vector<int>& home) {
    VaryingPropagation(obj, inferred, home).run();
}

std::vector<uint8_t> temporaries(const ShaderObject& obj) {
    std::vector<uint8_t> t(obj.symbols.size(), 0);
    for (size_t i = 0; i < t.size(); ++i) t[i] = obj.symbols[i].kind == SymbolKind::Temp;
    return t;
}

}  // namespace sheen
