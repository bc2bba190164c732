#include "const_eval.h"

#include "execute.h"
#include "registry.h"

#include <cmath>

namespace sheen {

namespace {

// A host that has nothing: folding must not depend on one.
class FoldingHost : public ShadingHost {
public:
    bool failed = false;
    void print(const std::string&) override { failed = true; }
    void error(const RuntimeError&) override { failed = true; }
    void warning(const RuntimeError&) override { failed = true; }
    bool query(const std::string&, const std::string&, HostValue&) override { return false; }
    bool current_to(const std::string&, std::array<float, 16>&) override { return false; }
    void clipping(float&, float&) override { failed = true; }
};

constexpr uint32_t kSceneDependent =
    kNotConstant | kQueriesHost | kCallsLights | kUsesTextures | kTracesRays | kSideEffects | kNeedsDerivatives;

bool foldable(const ShaderObject& obj, int begin, int end, int target) {
    for (int pc = begin; pc < end; ++pc) {
        const Instruction& ins = obj.code[size_t(pc)];
        // Control flow other than a plain if, and builtins that depend on the scene.
        if ((ins.op.control() && ins.op != "if") || (ins.op.builtin_flags() & kSceneDependent)) return false;
        bool result_is_color = !ins.args.empty() && obj.symbols[size_t(ins.args[0])].type.is_color();
        for (size_t i = 0; i < ins.args.size(); ++i) {
            int sym = ins.args[i];
            const Symbol& s = obj.symbols[size_t(sym)];
            // Named coordinate systems belong to the scene; color spaces do not.
            if (ins.op == "construct" && s.type.is_string() && !result_is_color) return false;
            if (s.kind != SymbolKind::Const && s.kind != SymbolKind::Temp && sym != target) return false;
        }
    }
    return true;
}

}  // namespace

bool evaluate_constant(const ShaderObject& obj, int begin, int end, int target, ConstValue& out) {
    if (begin >= end || !foldable(obj, begin, end, target)) return false;
    ShaderObject piece;
    piece.kind = obj.kind;
    piece.name = obj.name;
    piece.source_files = obj.source_files;
    piece.symbols = obj.symbols;
    // Only constants keep their values: the code reads nothing else, and the
    // target starts with no value of its own.
    for (Symbol& s : piece.symbols) {
        if (s.kind == SymbolKind::Const) continue;
        s = Symbol{s.name, s.type, Storage::Uniform, SymbolKind::Local, false, {}, {}, 0, 0};
    }
    for (int pc = begin; pc < end; ++pc) {
        Instruction ins = obj.code[size_t(pc)];
        for (int& j : ins.jump)
            if (j >= 0) j -= begin;
        piece.code.push_back(std::move(ins));
    }
    auto master = std::make_shared<const ShaderMaster>(std::move(piece));
    for (const PreparedOp& op : master->ops())
        if (op.kind == PreparedOp::Kind::Missing) return false;
    ShaderInstance instance(master);
    FoldingHost host;
    Execution exec(instance, host);
    bool ok = exec.run(Grid::batch(1)) && !host.failed;
    const Arg& v = exec.symbol(target);
    if (!ok) return false;
    out = ConstValue{};
    for (int e = 0; e < v.elements; ++e) {
        if (v.type.base == BaseType::String) {
            out.strings.push_back(*v.str(0, e));
            continue;
        }
        for (int c = 0; c < v.comps; ++c) {
            float f = v.at(c, 0, e);
            if (!std::isfinite(f)) return false;
            out.floats.push_back(f);
        }
    }
    return true;
}

}  // namespace sheen
