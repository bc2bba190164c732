// Which parameters the optimizer can only compute with: their values decide
// no fold, branch or lookup, but through the algebra identities at 0 and 1.
// Specialization leaves such a parameter a parameter when its value is not
// 0 or 1, so that instances that differ only in it share one specialized
// code (ShaderInstance::specialize).
#include "code_edit.h"
#include "optimize.h"

namespace sheen {

namespace {

// The ops through which a value stays "a number computed with": the
// algebra identities are the only rules that look at their constant inputs.
bool arithmetic(Op op) {
    return op == Op::assign() || op == "add" || op == "sub" || op == "mul" || op == "div" || op == "neg" ||
           op == "madd";
}

bool number_or_triple(const Symbol& s) { return s.type.arraylen == 0 && (s.type.is_float() || s.type.is_triple()); }

// Whether everything computed from `param` is read only by arithmetic and
// by ops that never fold. `derived` is scratch, one entry per symbol.
bool only_computed_with(const ShaderObject& obj, int param, std::vector<uint8_t>& derived) {
    std::fill(derived.begin(), derived.end(), 0);
    derived[size_t(param)] = 1;
    // Until no new symbol is derived: a loop can read a value before the
    // instruction that derives it.
    for (bool grew = true; grew;) {
        grew = false;
        for (const Instruction& ins : obj.code) {
            bool reads_derived = false;
            for (size_t i = 0; i < ins.args.size() && !reads_derived; ++i)
                reads_derived = reads_operand(ins, i) && derived[size_t(ins.args[i])];
            if (!reads_derived) continue;
            if (is_control(ins.op)) return false;  // a condition, a light category, an angle
            if (!arithmetic(ins.op)) {
                if (op_traits(ins).foldable) return false;  // a fold would compute with its value
                continue;  // data for a built-in that never folds
            }
            for (size_t i = 0; i < ins.args.size(); ++i)
                if (ins.writes(i) && !derived[size_t(ins.args[i])]) derived[size_t(ins.args[i])] = 1, grew = true;
        }
    }
    return true;
}

}  // namespace

std::vector<uint8_t> arithmetic_only_params(const ShaderObject& obj) {
    std::vector<uint8_t> result(obj.symbols.size(), 0), derived(obj.symbols.size(), 0);
    for (size_t i = 0; i < obj.symbols.size(); ++i) {
        const Symbol& s = obj.symbols[i];
        if (s.kind == SymbolKind::Param && !s.output && s.storage == Storage::Uniform && number_or_triple(s))
            result[i] = only_computed_with(obj, int(i), derived);
    }
    return result;
}

}  // namespace sheen
