// Loop-invariant hoisting: a pure instruction in a loop whose inputs the
// loop never writes, and whose result is written nowhere else and read only
// inside the loop, moves before the loop. It then runs once instead of once
// per iteration, and, when its inputs are uniform, once per grid (uniform
// demotion sees it outside the loop's varying control).
#include "code_edit.h"
#include "optimize.h"

namespace sheen {

namespace {

// Whether the instruction at pc is reached from the loop at `loop` through
// nothing but if, loop and functioncall blocks: lighting and gather bodies
// rerun with new L and Cl, which are not written by instructions.
bool plain_nesting(const ShaderObject& obj, int loop, int pc) {
    for (int k = loop + 1; k < pc; ++k) {
        const Instruction& ins = obj.code[size_t(k)];
        int end = construct_end(ins);
        if (end > pc && ins.op != "if" && ins.op != "loop" && ins.op != "functioncall") return false;
    }
    return true;
}

bool hoist_from(ShaderObject& obj, int loop, const SymbolUses& uses, CodeEdit& edit) {
    int end = construct_end(obj.code[size_t(loop)]);
    std::vector<int> writes_inside(obj.symbols.size(), 0);
    std::vector<int> reads_inside(obj.symbols.size(), 0);
    for (int pc = loop + 1; pc < end; ++pc) {
        const Instruction& ins = obj.code[size_t(pc)];
        for (size_t i = 0; i < ins.args.size(); ++i) {
            if (ins.writes(i)) ++writes_inside[size_t(ins.args[i])];
            if (reads_operand(ins, i)) ++reads_inside[size_t(ins.args[i])];
        }
    }
    bool changed = false;
    for (int pc = loop + 1; pc < end; ++pc) {
        const Instruction& ins = obj.code[size_t(pc)];
        OpTraits traits = op_traits(obj, ins);
        if (!traits.hoistable || !traits.whole_write) continue;
        int dst = ins.args[0];
        const Symbol& d = obj.symbols[size_t(dst)];
        if (observable(d) || d.type.arraylen != 0 || uses.writes[size_t(dst)] != 1) continue;
        if (uses.reads[size_t(dst)] != reads_inside[size_t(dst)]) continue;
        bool invariant = true;
        for (size_t i = 1; i < ins.args.size(); ++i) invariant = invariant && writes_inside[size_t(ins.args[i])] == 0;
        if (!invariant || !plain_nesting(obj, loop, pc)) continue;
        edit.insert_before(loop, ins);
        edit.remove(pc);
        // Its result is now written outside: later candidates may read it.
        writes_inside[size_t(dst)] = 0;
        changed = true;
    }
    return changed;
}

}  // namespace

bool hoist_loop_invariants(ShaderObject& obj) {
    bool changed = false;
    for (bool again = true; again;) {
        again = false;
        SymbolUses uses = count_uses(obj);
        CodeEdit edit(obj);
        for (int pc = int(obj.main_begin); pc < int(obj.code.size()); ++pc)
            if (obj.code[size_t(pc)].op == "loop" && hoist_from(obj, pc, uses, edit)) {
                again = changed = true;
                break;  // one loop per round: the edit renumbers
            }
        edit.apply(obj);
    }
    return changed;
}

}  // namespace sheen
