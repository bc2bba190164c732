#include "lower.h"

#include "bind_args.h"
#include "code_edit.h"
#include "const_eval.h"
#include "globals.h"
#include "needs.h"
#include "registry.h"
#include "storage.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>
#include <unordered_map>

namespace sheen {

namespace {

constexpr int kNone = -1;

class Lowering {
public:
    Lowering(const ShaderDecl& shader, Diagnostics& diags, Dialect dialect)
        : shader_(shader), diags_(diags), dialect_(dialect) {}

    ShaderObject run() {
        obj_.kind = ShaderKind(int(shader_.type));
        obj_.name = shader_.name;
        frames_.push_back({});
        for (auto& p : shader_.params) param(*p);
        obj_.main_begin = int(obj_.code.size());
        for (auto& p : shader_.params)
            if (p->written_as_copy) frames_.back().vars[p.get()] = copy_of(frames_.back().vars.at(p.get()), *p);
        block(*shader_.body);
        infer_storage();
        compute_needs(obj_);
        return std::move(obj_);
    }

private:
    const ShaderDecl& shader_;
    Diagnostics& diags_;
    Dialect dialect_;
    ShaderObject obj_;
    SourceLoc loc_;  // the statement or expression being lowered, for instruction lines
    // Where each instruction of obj_.code came from, column included (the
    // object code keeps file and line only), for the storage diagnostics.
    std::vector<SourceLoc> code_locs_;

    // Variables of the shader body and of each inlined call, innermost last.
    struct Frame {
        std::unordered_map<const VarDecl*, int> vars;
        int result = kNone;
    };
    std::vector<Frame> frames_;
    std::unordered_map<const VarDecl*, int> globals_;
    std::map<std::pair<std::string, std::vector<float>>, int> float_consts_;
    std::map<std::string, int> string_consts_;
    std::unordered_map<int, int> file_index_;
    int temps_ = 0;
    std::vector<int> promoted_;  // locals whose storage infer_storage() decides
    // Where each local's declaration is (the index of the next instruction),
    // and each value stored into a uniform local: the symbols made while
    // computing it and the store. infer_storage() lets a value stored in the
    // construct its local is declared in be uniform under varying control.
    std::unordered_map<int, int> declared_at_;
    struct UniformStore {
        int target, first_symbol, end_symbol, pc;
    };
    std::vector<UniformStore> uniform_stores_;
    // Lowers a value into `target` with `lower`, noting the store when the
    // target is a uniform local.
    template <class Lower>
    void store_into(int target, Lower lower) {
        const Symbol& t = obj_.symbols[size_t(target)];
        bool noted = t.kind == SymbolKind::Local && t.storage == Storage::Uniform && !t.type.is_array();
        int first = int(obj_.symbols.size());
        lower();
        if (noted) uniform_stores_.push_back({target, first, int(obj_.symbols.size()), here() - 1});
    }

    // ---- symbols -------------------------------------------------------------

    int add_symbol(Symbol s) {
        obj_.symbols.push_back(std::move(s));
        return int(obj_.symbols.size()) - 1;
    }

    // Temporaries start uniform; infer_storage() makes varying the ones that
    // receive varying values or are written under varying control flow.
    int temp(TypeDesc type) {
        Symbol s;
        s.name = fmt::format("$tmp{}", ++temps_);
        s.type = type;
        s.storage = Storage::Uniform;
        s.kind = SymbolKind::Temp;
        return add_symbol(std::move(s));
    }

    int const_floats(TypeDesc type, std::vector<float> values) {
        auto key = std::make_pair(type.name(), values);
        if (auto it = float_consts_.find(key); it != float_consts_.end()) return it->second;
        Symbol s;
        s.name = fmt::format("$const{}", float_consts_.size() + string_consts_.size() + 1);
        s.type = type;
        s.kind = SymbolKind::Const;
        s.value.floats = std::move(values);
        int id = add_symbol(std::move(s));
        float_consts_.emplace(key, id);
        return id;
    }
    int const_float(float f) { return const_floats(TypeDesc(BaseType::Float), {f}); }
    int const_string(const std::string& text) {
        if (auto it = string_consts_.find(text); it != string_consts_.end()) return it->second;
        Symbol s;
        s.name = fmt::format("$const{}", float_consts_.size() + string_consts_.size() + 1);
        s.type = TypeDesc(BaseType::String);
        s.kind = SymbolKind::Const;
        s.value.strings = {text};
        int id = add_symbol(std::move(s));
        string_consts_.emplace(text, id);
        return id;
    }

    bool is_varying(int sym) const { return obj_.symbols[sym].storage == Storage::Varying; }
    // c[i] on a color, point, vector or normal (the dialect's comp(c, i)).
    bool indexes_components(int indexed) const { return type_of(indexed).is_triple() && !type_of(indexed).is_array(); }
    TypeDesc type_of(int sym) const { return obj_.symbols[sym].type; }

    int global(const VarDecl* g) {
        if (auto it = globals_.find(g); it != globals_.end()) return it->second;
        Symbol s;
        s.name = g->name;
        s.type = g->type;
        s.storage = g->storage;
        s.kind = SymbolKind::Global;
        int id = add_symbol(std::move(s));
        globals_.emplace(g, id);
        return id;
    }

    // The symbol of a variable reference, seen from the innermost frame.
    int variable(const VarDecl* v) {
        if (v->extern_target) v = v->extern_target;
        if (v->kind == VarKind::Global) return global(v);
        for (size_t i = frames_.size(); i-- > 0;)
            if (auto it = frames_[i].vars.find(v); it != frames_[i].vars.end()) return it->second;
        diags_.error(loc_, fmt::format("internal error: no storage for '{}'", v->name));
        return const_float(0);
    }

    int new_variable(const VarDecl& v, SymbolKind kind, Storage storage) {
        Symbol s;
        // Inlined functions may declare the same name again; keep names unique and readable.
        s.name = frames_.size() > 1 ? fmt::format("{}@{}", v.name, obj_.symbols.size()) : v.name;
        s.type = v.type;
        s.storage = storage;
        s.kind = kind;
        s.output = v.output;
        int id = add_symbol(std::move(s));
        frames_.back().vars[&v] = id;
        return id;
    }

    // ---- instructions ----------------------------------------------------------

    int file_of(SourceLoc loc) {
        if (auto it = file_index_.find(loc.file); it != file_index_.end()) return it->second;
        obj_.source_files.push_back(diags_.sources().path(loc.file));
        int id = int(obj_.source_files.size()) - 1;
        file_index_.emplace(loc.file, id);
        return id;
    }

    int emit(const std::string& op, std::vector<int> args, uint32_t written = 0) {
        Instruction ins;
        ins.op = op;
        ins.args = std::move(args);
        ins.written = written;
        ins.file = loc_.file >= 0 ? file_of(loc_) : 0;
        ins.line = loc_.line;
        if (obj_.source_files.empty()) obj_.source_files.push_back("");
        obj_.code.push_back(std::move(ins));
        code_locs_.push_back(loc_);
        return int(obj_.code.size()) - 1;
    }
    int here() const { return int(obj_.code.size()); }

    void assign(int dst, int src) {
        if (dst == src) return;
        emit("assign", {dst, src}, 1u);
    }

    // The copy that a body writes in place of a parameter or formal it may
    // not write (VarDecl::written_as_copy): a variable of its own, set from
    // the original where the body begins.
    int copy_of(int original, const VarDecl& v) {
        Symbol s;
        s.name = fmt::format("{}$copy{}", v.name, obj_.symbols.size());
        s.type = v.type;
        s.storage = v.promoted ? Storage::Uniform : v.storage;
        s.kind = SymbolKind::Local;
        int id = add_symbol(std::move(s));
        if (v.promoted) promoted_.push_back(id);
        assign(id, original);
        return id;
    }

    // `src` as a value of `type` (floats promote; points, vectors and normals share values).
    int convert(int src, TypeDesc type) {
        TypeDesc from = type_of(src);
        if (from == type || type.is_void()) return src;
        if (from.is_pointlike() && type.is_pointlike() && !type.is_array()) return src;
        int t = temp(type);
        assign(t, src);
        return t;
    }

    // ---- parameters and declarations --------------------------------------------

    void param(const VarDecl& p) {
        int id = new_variable(p, SymbolKind::Param, p.storage);
        Symbol& s = obj_.symbols[id];
        if (!p.init) return;
        std::string space;
        if (literal_value(*p.init, p.type, s.value, &space)) {
            s.space = space;
            return;
        }
        s.value = ConstValue{};
        int begin = here();
        loc_ = p.init->loc;
        init_variable(p, id);
        ConstValue folded;
        if (evaluate_constant(obj_, begin, here(), id, folded)) {
            // A default computed from constants is stored as its value (sltell
            // shows it; the instance needs no init code).
            obj_.code.resize(size_t(begin));
            code_locs_.resize(size_t(begin));
            obj_.symbols[id].value = std::move(folded);
            return;
        }
        obj_.symbols[id].init_begin = begin;
        obj_.symbols[id].init_end = here();
    }

    void init_variable(const VarDecl& v, int id) {
        if (v.init_is_list) {
            for (size_t i = 0; i < v.init->args.size(); ++i) {
                int val = convert(expr(*v.init->args[i]), v.type.element());
                emit("aassign", {id, const_float(float(i)), val}, 1u);
            }
            return;
        }
        int val = expr(*v.init);
        if (v.type.is_array()) emit("arrayassign", {id, val}, 1u);  // a resizable array's (sema's whole_array_assignment)
        else assign(id, convert(val, v.type));
    }

    void declaration(const VarDecl& v) {
        if (v.is_extern) return;
        // A local the checker promoted starts uniform in each inlined copy,
        // and infer_storage() makes varying the copies that need it.
        int id = new_variable(v, SymbolKind::Local, v.promoted ? Storage::Uniform : v.storage);
        if (v.promoted) promoted_.push_back(id);
        declared_at_[id] = here();
        // A resizable array is empty, or as long as its {...} list, each
        // time its declaration runs (a declaration in a loop starts afresh).
        if (v.type.is_resizable())
            emit("resize", {id, const_float(v.init && v.init_is_list ? float(v.init->args.size()) : 0.f)}, 1u);
        if (v.init) store_into(id, [&] { init_variable(v, id); });
    }

    // ---- statements -------------------------------------------------------------

    void block(const Stmt& s) {
        for (auto& st : s.body) stmt(*st);
    }

    void stmt(const Stmt& s) {
        loc_ = s.loc;
        switch (s.kind) {
        case StmtKind::Block: block(s); return;
        case StmtKind::Empty: case StmtKind::Function: return;
        case StmtKind::Expr: expr(*s.expr); return;
        case StmtKind::Decl:
            for (auto& v : s.decls) declaration(*v);
            return;
        case StmtKind::If: {
            int cond = expr(*s.expr);
            loc_ = s.loc;
            int op = emit("if", {cond});
            stmt(*s.body[0]);
            obj_.code[op].jump[0] = here();
            if (s.body.size() > 1) stmt(*s.body[1]);
            obj_.code[op].jump[1] = here();
            return;
        }
        case StmtKind::While: case StmtKind::For: loop(s); return;
        case StmtKind::Break: case StmtKind::Continue:
            emit(s.kind == StmtKind::Break ? "break" : "continue", {const_float(float(s.count))});
            return;
        case StmtKind::Return: {
            // By value: lowering the expression may inline calls, which grow frames_.
            int result = frames_.back().result;
            if (s.expr && result != kNone) assign(result, convert(expr(*s.expr), type_of(result)));
            loc_ = s.loc;
            emit("return", {});
            return;
        }
        case StmtKind::Illuminance: case StmtKind::Illuminate: case StmtKind::Solar: case StmtKind::Gather:
            lighting(s);
            return;
        }
    }

    // loop cond: [condition code] [body] [step]; jumps: condition, body, step, end.
    void loop(const Stmt& s) {
        if (s.init) expr(*s.init);
        loc_ = s.loc;
        int cond = temp(TypeDesc(BaseType::Float));
        int op = emit("loop", {cond}, 0);
        obj_.code[op].jump[0] = here();
        assign(cond, expr(*s.expr));
        obj_.code[op].jump[1] = here();
        stmt(*s.body[0]);
        obj_.code[op].jump[2] = here();
        if (s.step) expr(*s.step);
        obj_.code[op].jump[3] = here();
    }

    void lighting(const Stmt& s) {
        static const char* ops[] = {"illuminance", "illuminate", "solar", "gather"};
        int k = s.kind == StmtKind::Illuminance ? 0 : s.kind == StmtKind::Illuminate ? 1 : s.kind == StmtKind::Solar ? 2 : 3;
        std::vector<int> args;
        for (auto& a : s.args) args.push_back(expr(*a));
        // Positions, axes and angles as the statement wants them.
        size_t first = !args.empty() && type_of(args[0]).is_string() ? 1 : 0;
        if (s.kind == StmtKind::Gather) first = 1;
        static const TypeDesc forms[] = {TypeDesc(BaseType::Point), TypeDesc(BaseType::Vector), TypeDesc(BaseType::Float)};
        for (size_t i = first, j = s.kind == StmtKind::Solar ? 1 : 0; i < args.size() && j < 3; ++i, ++j)
            args[i] = convert(args[i], forms[j]);
        loc_ = s.loc;
        // gather writes its output variables: the values after "surface:NAME"
        // and "ray:NAME" (the other pairs are options it reads).
        uint32_t written = 0;
        for (size_t i = 6; s.kind == StmtKind::Gather && i < args.size() && i < 32; i += 2)
            if (s.args[i - 1]->kind == ExprKind::String && s.args[i - 1]->text.find(':') != std::string::npos)
                written |= 1u << i;
        int op = emit(ops[k], args, written);
        stmt(*s.body[0]);
        obj_.code[op].jump[0] = here();
        if (s.body.size() > 1) stmt(*s.body[1]);
        obj_.code[op].jump[1] = here();
    }

    // ---- expressions ------------------------------------------------------------

    int expr(const Expr& e) {
        SourceLoc saved = loc_;
        loc_ = e.loc;
        int r = expr_inner(e);
        loc_ = saved;
        return r;
    }

    int expr_inner(const Expr& e) {
        switch (e.kind) {
        case ExprKind::Number: return const_float(float(e.number));
        case ExprKind::String: return const_string(e.text);
        case ExprKind::Name:
            if (!e.var) return const_float(float(M_PI));
            return variable(e.var);
        case ExprKind::Unary: {
            int a = expr(*e.args[0]);
            if (e.op == '+') return a;
            int t = temp(e.type);
            emit(e.op == '-' ? "neg" : "not", {t, a}, 1u);
            return t;
        }
        case ExprKind::Binary: return binary(e);
        case ExprKind::Assign: return assignment(e);
        case ExprKind::Ternary: return ternary(e);
        case ExprKind::Call: return e.function ? inline_call(e) : builtin_call(e);
        case ExprKind::Index: {
            int a = expr(*e.args[0]);
            int i = expr(*e.args[1]);
            int t = temp(e.type);
            // A color indexed like an array (the dialect's c[i]) is comp(c, i).
            emit(indexes_components(a) ? "comp" : "aref", {t, a, i}, 1u);
            return t;
        }
        case ExprKind::Cast: return cast(e);
        case ExprKind::Tuple: return tuple(e, e.type, "");
        }
        return kNone;
    }

    int binary(const Expr& e) {
        static const char* ops[] = {"add", "sub", "mul", "div", "dot", "cross", "lt", "le",
                                    "gt",  "ge",  "eq",  "neq", "and", "or"};
        int a = expr(*e.args[0]);
        int b = expr(*e.args[1]);
        // A float operand of triple arithmetic needs no promotion: the kernels
        // apply a one-component operand to every component.
        int t = temp(e.type);
        emit(ops[int(e.binop)], {t, a, b}, 1u);
        return t;
    }

    int assignment(const Expr& e) {
        const Expr& lhs = *e.args[0];
        const VarDecl* v = lhs.kind == ExprKind::Name ? lhs.var : nullptr;
        if (v && v->extern_target) v = v->extern_target;
        if (!v || v->kind == VarKind::Global) return assign_value(e);
        int result = kNone;
        store_into(variable(v), [&] { result = assign_value(e); });
        return result;
    }

    int assign_value(const Expr& e) {
        const Expr& lhs = *e.args[0];
        int value;
        if (e.op == '=') {
            value = expr(*e.args[1]);
        } else {
            static const std::map<char, const char*> ops = {{'+', "add"}, {'-', "sub"}, {'*', "mul"}, {'/', "div"}};
            int cur = expr(lhs);
            int rhs = expr(*e.args[1]);
            TypeDesc lt = type_of(cur);
            value = temp(lt);
            emit(ops.at(e.op), {value, cur, rhs}, 1u);
        }
        if (lhs.kind == ExprKind::Index) {
            int arr = expr(*lhs.args[0]);
            int idx = expr(*lhs.args[1]);
            bool component = indexes_components(arr);
            int v = convert(value, component ? TypeDesc(BaseType::Float) : type_of(arr).element());
            emit(component ? "setcomp" : "aassign", {arr, idx, v}, 1u);
            return v;
        }
        int dst = variable(lhs.var);
        if (type_of(dst).is_array()) {  // whole arrays, one of them resizable (sema's whole_array_assignment)
            emit("arrayassign", {dst, value}, 1u);
            return dst;
        }
        assign(dst, convert(value, type_of(dst)));
        return dst;
    }

    // c ? a : b runs only the branch each point takes.
    int ternary(const Expr& e) {
        int cond = expr(*e.args[0]);
        int result = temp(e.type);
        int op = emit("if", {cond});
        assign(result, convert(expr(*e.args[1]), e.type));
        obj_.code[op].jump[0] = here();
        assign(result, convert(expr(*e.args[2]), e.type));
        obj_.code[op].jump[1] = here();
        return result;
    }

    int tuple(const Expr& e, TypeDesc type, const std::string& space) {
        ConstValue folded;
        if (space.empty() && literal_value(e, type, folded)) return const_floats(type, folded.floats);
        std::vector<int> args;
        int t = temp(type);
        args.push_back(t);
        if (!space.empty()) args.push_back(const_string(space));
        for (auto& a : e.args) args.push_back(expr(*a));
        emit("construct", args, 1u);
        return t;
    }

    // type "space" value: components given in a named space (or color space).
    int cast(const Expr& e) {
        const Expr& a = *e.args[0];
        TypeDesc to = e.cast_type;
        if (a.kind == ExprKind::Tuple) return tuple(a, to, e.text);
        int v = expr(a);
        if (e.text.empty()) {
            if (type_of(v).is_triple() && to.is_triple() && type_of(v) != to) {
                // A cast between triples keeps the numbers and changes the type.
                int t = temp(to);
                assign(t, v);
                return t;
            }
            return convert(v, to);
        }
        v = convert(v, to);
        int t = temp(to);
        if (to.is_matrix() || to.is_color() || type_of(v).is_float()) {
            emit("construct", {t, const_string(e.text), v}, 1u);
            return t;
        }
        const char* fn = to.base == BaseType::Point ? "transform" : to.base == BaseType::Vector ? "vtransform" : "ntransform";
        emit(fn, {t, const_string(e.text), const_string("current"), v}, 1u);
        return t;
    }

    // ---- calls --------------------------------------------------------------------

    int builtin_call(const Expr& e) {
        const BuiltinSignature& sig = *e.builtin;
        std::vector<int> args;
        uint32_t written = 0;
        int result = kNone;
        if (!sig.result.is_void()) {
            result = temp(sig.result);
            args.push_back(result);
            written |= 1u;
        }
        std::vector<const BuiltinParam*> formals = bind_arguments(sig, e.args.size());
        int channel = kNone;
        for (size_t i = 0; i < e.args.size(); ++i) {
            const Expr& a = *e.args[i];
            const BuiltinParam* p = formals[i];
            int v;
            if (i == 0 && a.kind == ExprKind::Index && a.args[0]->type.is_string()) {
                v = expr(*a.args[0]);  // "name"[channel]
                channel = expr(*a.args[1]);
            } else {
                v = expr(a);
            }
            if (p && p->kind == ParamKind::Single && !p->output && !p->type.is_array()) v = convert(v, p->type);
            // Of an `output params...` list only the values sema marked are written.
            if (p && p->output && (p->kind != ParamKind::OptionPairs || a.written_by_call)) written |= 1u << args.size();
            args.push_back(v);
        }
        if (changes_length(e.text)) check_resizable(*e.args[0], args[result != kNone ? 1 : 0]);
        if (channel != kNone) {
            args.push_back(const_string("channel"));
            args.push_back(channel);
        }
        // The checker knows which signatures give varying results from
        // uniform arguments (random, lighting); infer_storage() does the rest.
        if (result != kNone && e.storage == Storage::Varying && (sig.flags & kAlwaysVarying))
            obj_.symbols[result].storage = Storage::Varying;
        // A plugin shadeop is called by its name; the object names its plugin.
        if (sig.flags & kPlugin) obj_.plugins.push_back({sig.plugin, sig.prototype});
        emit(e.text, args, written);
        return result != kNone ? result : const_float(0);
    }

    // push(), pop(), resize() and reserve() change an array's length.
    static bool changes_length(const std::string& function) {
        return function == "push" || function == "pop" || function == "resize" || function == "reserve";
    }
    // Only a resizable array has a length that changes; an unsized formal
    // takes fixed arrays too, and only its inlined copy knows which it got.
    void check_resizable(const Expr& arg, int array) {
        TypeDesc t = type_of(array);
        if (t.is_resizable()) return;
        if (arg.var && arg.var->kind == VarKind::FunctionFormal)
            diags_.error(arg.loc, fmt::format("formal '{}' is given an array of fixed length {} in this call, whose "
                                              "length push(), pop(), resize() and reserve() cannot change: pass a "
                                              "resizable array",
                                              arg.text, t.arraylen));
        else
            diags_.error(arg.loc, fmt::format("'{}' is an array of fixed length {}, which push(), pop(), resize() "
                                              "and reserve() cannot change: declare it '{} {}[]' to make it resizable",
                                              arg.text, t.arraylen, base_type_name(t.base), arg.text));
    }

    // Inlines a user function: formals alias the arguments (the language passes
    // by reference; the checker lets a body write only its output formals).
    int inline_call(const Expr& e) {
        const FunctionDecl& f = *e.function;
        std::vector<int> actuals;
        for (auto& a : e.args) actuals.push_back(expr(*a));
        Frame frame;
        for (size_t i = 0; i < f.formals.size(); ++i) {
            const VarDecl& formal = *f.formals[i];
            int a = actuals[i];
            // A float passed for a triple formal is promoted into a copy;
            // otherwise the formal is the argument itself.
            frame.vars[&formal] = formal.output || formal.type.is_array() ? a
                                  : formal.written_as_copy ? copy_of(convert(a, formal.type), formal)
                                                           : convert(a, formal.type);
        }
        if (!f.result.is_void()) frame.result = temp(f.result);
        int result = frame.result;
        frames_.push_back(std::move(frame));
        int op = emit("functioncall", {const_string(f.name)});
        SourceLoc saved = loc_;
        block(*f.body);
        loc_ = saved;
        obj_.code[op].jump[0] = here();
        frames_.pop_back();
        // Output arguments that were array elements: store the result back.
        for (size_t i = 0; i < f.formals.size(); ++i) {
            const Expr& a = *e.args[i];
            if (f.formals[i]->output && a.kind == ExprKind::Index) {
                int arr = expr(*a.args[0]);
                int idx = expr(*a.args[1]);
                emit(indexes_components(arr) ? "setcomp" : "aassign", {arr, idx, actuals[i]}, 1u);
            }
        }
        return result != kNone ? result : const_float(0);
    }

    // ---- storage ------------------------------------------------------------------

    void infer_storage();
    std::vector<int> temporaries_homes() const;
    bool check_uniform_stores();
    std::string enclosing_call(size_t pc) const;
};

void Lowering::infer_storage() {
    std::vector<uint8_t> inferred = temporaries(obj_);
    for (int id : promoted_) inferred[size_t(id)] = 1;
    std::vector<int> home = temporaries_homes();
    propagate_varying(obj_, inferred, home);
    while (check_uniform_stores()) propagate_varying(obj_, inferred, home);
}

static bool writes_symbol(const Instruction& ins, int sym) {
    for (size_t i = 0; i < ins.args.size(); ++i)
        if (ins.writes(i) && ins.args[i] == sym) return true;
    return false;
}

// `uniform float r2 = rad * rad;` in a function called under a varying
// condition, or in the body of a varying `if`: the product is the same at
// every point the construct runs for, and r2 lives only there, so its
// temporaries need not be varying for the control around the construct
// (only for that inside it, such as an inlined function's own varying
// returns). A local declared outside the construct keeps the older value
// at the points that skip it, and is not helped (check_uniform_stores).
std::vector<int> Lowering::temporaries_homes() const {
    std::vector<int> home(obj_.symbols.size(), kNoHome);
    // The innermost construct around instruction pc (kNoHome for none).
    auto construct_of = [&](int pc) {
        int inner = kNoHome;
        for (int j = 0; j < pc && j < here(); ++j)
            if (obj_.code[size_t(j)].op.control() && construct_end(obj_.code[size_t(j)]) > pc) inner = j;
        return inner;
    };
    for (const UniformStore& s : uniform_stores_) {
        auto declared = declared_at_.find(s.target);
        if (declared == declared_at_.end() || s.pc < 0 || !writes_symbol(obj_.code[size_t(s.pc)], s.target)) continue;
        int construct = construct_of(s.pc);
        if (construct == kNoHome || construct_of(declared->second) != construct) continue;
        for (int t = s.first_symbol; t < s.end_symbol; ++t)
            if (obj_.symbols[size_t(t)].kind == SymbolKind::Temp) home[size_t(t)] = construct;
    }
    return home;
}

// The checker rejects varying values stored into uniform variables in the
// source; an inlined function can still do it with the arguments of one
// call (an unqualified formal given a varying value). The dialect makes
// such a local varying in that copy (docs/dialect.md, class 2); returns
// whether it did, since what the local feeds must then be inferred again.
bool Lowering::check_uniform_stores() {
    bool promoted = false;
    for (size_t pc = 0; pc < obj_.code.size(); ++pc) {
        const Instruction& ins = obj_.code[pc];
        bool varying_input = false;
        for (size_t i = 0; i < ins.args.size(); ++i)
            if (!ins.writes(i) && is_varying(ins.args[i])) varying_input = true;
        // Message passing converts at run time, and reports failure by its result.
        if (!varying_input || (ins.op.builtin_flags() & kQueriesHost)) continue;
        for (size_t i = 0; i < ins.args.size(); ++i) {
            Symbol& sym = obj_.symbols[ins.args[i]];
            if (!ins.writes(i) || sym.kind == SymbolKind::Temp || sym.storage != Storage::Uniform) continue;
            SourceLoc at = code_locs_[pc];
            std::string name = sym.name.substr(0, sym.name.find('@'));
            if (dialect_.lenient() && sym.kind == SymbolKind::Local) {
                std::string call = enclosing_call(pc);
                diags_.warning(at, fmt::format("uniform variable '{}' is made varying{}: it is assigned a value that "
                                               "differs between points (-std=ri32 rejects this)",
                                               name, call.empty() ? "" : " in this call of '" + call + "'"));
                sym.storage = Storage::Varying;
                promoted = true;
                continue;
            }
            if (dialect_.lenient() && sym.kind == SymbolKind::Param)
                diags_.error(at, fmt::format("uniform parameter '{}' is assigned a value that differs between points; "
                                             "a parameter's storage class is part of the shader's interface, so it "
                                             "is not made varying for you: declare it varying",
                                             name));
            else if (sym.kind == SymbolKind::Global)
                diags_.error(at, fmt::format("'{}' is uniform and is assigned a value that differs between points "
                                             "(from a varying argument of a function{})",
                                             name, enclosing_call(pc).empty() ? "" : " '" + enclosing_call(pc) + "'"));
            else
                diags_.error(at, fmt::format("uniform variable '{}' is assigned a value that differs between points "
                                             "(from a varying argument of a function, or in a loop that some "
                                             "points leave early); declare it varying",
                                             name));
        }
    }
    return promoted;
}

// The innermost inlined function around instruction pc; empty in the body.
std::string Lowering::enclosing_call(size_t pc) const {
    std::string name;
    for (size_t j = 0; j < pc; ++j) {
        const Instruction& ins = obj_.code[j];
        if (ins.op == "functioncall" && size_t(ins.jump[0]) > pc)
            name = obj_.symbols[size_t(ins.args[0])].value.strings.at(0);
    }
    return name;
}

}  // namespace

ShaderObject lower(const ShaderDecl& shader, Diagnostics& diags, Dialect dialect) {
    return Lowering(shader, diags, dialect).run();
}

}  // namespace sheen
