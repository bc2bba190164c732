#include "code_edit.h"

#include "registry.h"

#include <algorithm>
#include <bit>

namespace sheen {

int construct_end(const Instruction& ins) {
    if (!ins.op.control()) return -1;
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

bool observable(const Symbol& s) { return s.kind == SymbolKind::Global || s.kind == SymbolKind::Param; }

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

SymbolUses count_uses(const ShaderObject& obj) {
    SymbolUses u;
    u.reads.assign(obj.symbols.size(), 0);
    u.writes.assign(obj.symbols.size(), 0);
    int* reads = u.reads.data();
    int* writes = u.writes.data();
    for (const Instruction& ins : obj.code) {
        bool partial = partial_write(ins.op);
        size_t n = ins.args.size();
        const int* args = ins.args.data();
        for (size_t i = 0; i < n; ++i) {
            bool written = ins.writes(i);
            reads[args[i]] += !written || partial;
            writes[args[i]] += written;
        }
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
