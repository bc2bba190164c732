#include "code_edit.h"

#include "registry.h"

#include <algorithm>
#include <bit>

namespace sheen {

// By first letter: the passes ask this of every instruction many times.
bool is_control(const std::string& op) {
    if (op.empty()) return false;
    switch (op[0]) {
    case 'i': return op == "if" || op == "illuminance" || op == "illuminate";
    case 'l': return op == "loop";
    case 'b': return op == "break";
    case 'c': return op == "continue";
    case 'f': return op == "functioncall";
    case 'r': return op == "return";
    case 's': return op == "solar";
    case 'g': return op == "gather";
    default: return false;
    }
}

int construct_end(const Instruction& ins) {
    if (ins.op == "if" || ins.op == "gather") return ins.jump[1];
    if (ins.op == "loop") return ins.jump[3];
    if (ins.op == "functioncall" || ins.op == "illuminance" || ins.op == "illuminate" || ins.op == "solar")
        return ins.jump[0];
    return -1;
}

std::vector<uint8_t> region_starts(const ShaderObject& obj) {
    size_t n = obj.code.size();
    std::vector<uint8_t> start(n + 1, 0);
    auto mark = [&](int pc) {
        if (pc >= 0 && size_t(pc) <= n) start[size_t(pc)] = 1;
    };
    mark(0);
    mark(obj.main_begin);
    for (const Symbol& s : obj.symbols)
        if (s.has_init_code()) mark(s.init_begin), mark(s.init_end);
    for (size_t pc = 0; pc < n; ++pc) {
        const Instruction& ins = obj.code[pc];
        if (!is_control(ins.op)) continue;
        mark(int(pc));
        mark(int(pc) + 1);
        for (int j : ins.jump) mark(j);
    }
    return start;
}

bool partial_write(const std::string& op) {
    if (op.size() < 7 || (op[0] != 'a' && op[0] != 's')) return false;
    return op == "aassign" || op == "setcomp" || op == "setxcomp" || op == "setycomp" || op == "setzcomp";
}

bool observable(const Symbol& s) { return s.kind == SymbolKind::Global || s.kind == SymbolKind::Param; }

namespace {

constexpr uint32_t kUnknownOp = 1u << 31;

// Every op's builtin flags (the union over its signatures) in one table:
// the operators that are not builtins have none, and are all pure. The
// passes ask for every instruction many times, so the table is open
// addressing on a cheap hash rather than a std::unordered_map.
class OpFlagTable {
public:
    OpFlagTable() {
        for (const char* o : {"assign", "add", "sub", "mul", "div", "neg", "not", "dot", "cross", "lt", "le", "gt",
                              "ge", "eq", "neq", "and", "or", "aref", "aassign", "construct", "madd"})
            insert(o, 0);
        for (const Builtin& b : BuiltinRegistry::standard().all()) {
            uint32_t flags = 0;
            for (const BuiltinSignature& s : b.signatures) flags |= s.flags;
            insert(b.name, flags);
        }
    }
    uint32_t find(const std::string& op) const {
        for (size_t h = hash(op);; h = (h + 1) % kSlots) {
            const Slot& s = slots_[h];
            if (s.name.empty()) return kUnknownOp;
            if (s.name == op) return s.flags;
        }
    }

private:
    static constexpr size_t kSlots = 1024;  // far more than the builtins: short probes
    struct Slot {
        std::string name;
        uint32_t flags = 0;
    };
    std::vector<Slot> slots_ = std::vector<Slot>(kSlots);

    static size_t hash(const std::string& s) {
        uint32_t h = 2166136261u;  // FNV-1a
        for (unsigned char c : s) h = (h ^ c) * 16777619u;
        return h % kSlots;
    }
    void insert(const std::string& name, uint32_t flags) {
        size_t h = hash(name);
        while (!slots_[h].name.empty() && slots_[h].name != name) h = (h + 1) % kSlots;
        slots_[h] = {name, flags};
    }
};

uint32_t op_flags(const std::string& op) {
    static const OpFlagTable table;
    return table.find(op);
}

}  // namespace

OpTraits op_traits(const ShaderObject& obj, const Instruction& ins) {
    OpTraits t;
    if (is_control(ins.op)) {
        t.control = true;
        return t;
    }
    uint32_t flags = op_flags(ins.op);
    if (flags & kUnknownOp) return t;  // unknown to the registry: leave it alone
    bool has_string = false;
    for (int a : ins.args) has_string = has_string || obj.symbols[size_t(a)].type.base == BaseType::String;
    constexpr uint32_t kScene = kNotConstant | kQueriesHost | kCallsLights | kUsesTextures | kTracesRays |
                                kSideEffects | kNeedsDerivatives | kAlwaysVarying;
    t.removable = !(flags & kSideEffects);
    t.foldable = t.removable && !(flags & kScene);
    t.repeatable = t.removable && !(flags & (kNotConstant | kTracesRays | kQueriesHost));
    t.whole_write = ins.written == 1u && !partial_write(ins.op) && !(flags & kQueriesHost);
    // Strings name spaces, patterns and formats, which can fail at run time;
    // aref fails out of range.
    t.hoistable = t.foldable && !has_string && ins.op != "aref" && !partial_write(ins.op);
    t.pointwise = !(flags & (kNeedsDerivatives | kCallsLights | kIlluminanceOnly | kTracesRays | kSideEffects |
                             kNotConstant));
    return t;
}

void CodeEdit::remove_range(int begin, int end) {
    for (int pc = begin; pc < end; ++pc) remove(pc);
}

void CodeEdit::apply(ShaderObject& obj) {
    if (!dirty_) return;
    dirty_ = false;
    size_t n = obj.code.size();
    // Insertions before the same instruction keep the order they were given in.
    std::stable_sort(inserted_.begin(), inserted_.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<int> where(n + 1, 0);  // the new index of old instruction pc's first emitted instruction
    std::vector<Instruction> code;
    std::vector<uint8_t> moved;  // per new instruction: 1 if it came from the old code
    code.reserve(n + inserted_.size());
    auto next = inserted_.begin();
    for (size_t pc = 0; pc <= n; ++pc) {
        where[pc] = int(code.size());
        for (; next != inserted_.end() && next->first == int(pc); ++next) {
            code.push_back(std::move(next->second));
            moved.push_back(0);
        }
        if (pc < n && !removed_[pc]) {
            code.push_back(std::move(obj.code[pc]));
            moved.push_back(1);
        }
    }
    auto remap = [&](int t) { return t < 0 ? t : where[size_t(std::min<int>(t, int(n)))]; };
    for (size_t i = 0; i < code.size(); ++i)
        if (moved[i])
            for (int& j : code[i].jump) j = remap(j);
    obj.main_begin = remap(obj.main_begin);
    for (Symbol& s : obj.symbols)
        if (s.has_init_code()) s.init_begin = remap(s.init_begin), s.init_end = remap(s.init_end);
    obj.code = std::move(code);
    removed_.assign(obj.code.size(), 0);
    inserted_.clear();
}

bool reads_operand(const Instruction& ins, size_t i) { return !ins.writes(i) || partial_write(ins.op); }

SymbolUses count_uses(const ShaderObject& obj) {
    SymbolUses u;
    u.reads.assign(obj.symbols.size(), 0);
    u.writes.assign(obj.symbols.size(), 0);
    for (const Instruction& ins : obj.code)
        for (size_t i = 0; i < ins.args.size(); ++i) {
            if (reads_operand(ins, i)) ++u.reads[size_t(ins.args[i])];
            if (ins.writes(i)) ++u.writes[size_t(ins.args[i])];
        }
    return u;
}

int next_use_in_region(const ShaderObject& obj, const std::vector<uint8_t>& region_start, size_t from, int sym) {
    for (size_t k = from + 1; k < obj.code.size() && !region_start[k]; ++k) {
        const auto& args = obj.code[k].args;
        if (std::find(args.begin(), args.end(), sym) != args.end()) return int(k);
    }
    return -1;
}

int constant_symbol(ShaderObject& obj, TypeDesc type, const ConstValue& value) {
    for (size_t i = 0; i < obj.symbols.size(); ++i) {
        const Symbol& s = obj.symbols[i];
        if (s.kind != SymbolKind::Const || !(s.type == type) || s.value.strings != value.strings) continue;
        // Bit for bit, so that -0 and 0 stay apart.
        if (s.value.floats.size() == value.floats.size() &&
            std::equal(s.value.floats.begin(), s.value.floats.end(), value.floats.begin(),
                       [](float a, float b) { return std::bit_cast<uint32_t>(a) == std::bit_cast<uint32_t>(b); }))
            return int(i);
    }
    Symbol s;
    s.name = "$k" + std::to_string(obj.symbols.size());
    s.type = type;
    s.kind = SymbolKind::Const;
    s.value = value;
    obj.symbols.push_back(std::move(s));
    return int(obj.symbols.size() - 1);
}

void drop_unused_symbols(ShaderObject& obj) {
    std::vector<uint8_t> used(obj.symbols.size(), 0);
    for (const Instruction& ins : obj.code)
        for (int a : ins.args) used[size_t(a)] = 1;
    std::vector<int> index(obj.symbols.size(), -1);
    std::vector<Symbol> kept;
    for (size_t i = 0; i < obj.symbols.size(); ++i) {
        if (!used[i] && !observable(obj.symbols[i])) continue;
        index[i] = int(kept.size());
        kept.push_back(std::move(obj.symbols[i]));
    }
    obj.symbols = std::move(kept);
    for (Instruction& ins : obj.code)
        for (int& a : ins.args) a = index[size_t(a)];
}

}  // namespace sheen
