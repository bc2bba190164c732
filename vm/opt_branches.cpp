// Control flow that the code no longer needs: an `if` on a constant keeps
// only the branch it takes; an `if` with two empty branches goes; and an
// inlined function body with no `return` loses its functioncall block (the
// block only exists to catch returns), which joins it to the code around
// it for the region-local passes.
#include "code_edit.h"
#include "optimize.h"

namespace sheen {

namespace {

// Whether [begin, end) holds a return of the functioncall whose body it is
// (returns inside nested functioncalls belong to those).
bool has_own_return(const ShaderObject& obj, int begin, int end) {
    for (int pc = begin; pc < end; ++pc) {
        const Instruction& ins = obj.code[size_t(pc)];
        if (ins.op == "return") return true;
        if (ins.op == "functioncall") pc = ins.jump[0] - 1;
    }
    return false;
}

}  // namespace

bool simplify_branches(ShaderObject& obj) {
    CodeEdit edit(obj);
    bool changed = false;
    for (int pc = 0; pc < int(obj.code.size()); ++pc) {
        if (edit.removed(pc)) continue;
        const Instruction& ins = obj.code[size_t(pc)];
        if (ins.op == "if") {
            int else_begin = ins.jump[0], end = ins.jump[1];
            const Symbol& cond = obj.symbols[size_t(ins.args[0])];
            if (cond.kind == SymbolKind::Const && !cond.value.floats.empty()) {
                edit.remove(pc);
                if (cond.value.floats[0] != 0.f) edit.remove_range(else_begin, end);
                else edit.remove_range(pc + 1, else_begin);
                changed = true;
            } else if (else_begin == pc + 1 && end == else_begin) {
                edit.remove(pc);
                changed = true;
            }
        } else if (ins.op == "functioncall" && !has_own_return(obj, pc + 1, ins.jump[0])) {
            edit.remove(pc);
            changed = true;
        }
    }
    edit.apply(obj);
    return changed;
}

}  // namespace sheen
