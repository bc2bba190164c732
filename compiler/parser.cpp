#include "parser.h"

#include <fmt/format.h>

#include <cmath>
#include <optional>
#include <vector>

namespace sheen {

const char* binop_spelling(BinOp op) {
    static const char* names[] = {"+", "-", "*", "/", ".", "^", "<", "<=", ">", ">=", "==", "!=", "&&", "||"};
    return names[int(op)];
}

namespace {

// Nesting deeper than this is refused rather than risking the stack.
constexpr int kMaxDepth = 1000;

struct SyntaxError {};  // unwinds to the nearest recovery point

bool is_type_keyword(Tok t) {
    switch (t) {
    case Tok::Float: case Tok::String: case Tok::Color: case Tok::Point: case Tok::Vector:
    case Tok::Normal: case Tok::Matrix: case Tok::Void: return true;
    default: return false;
    }
}

BaseType keyword_type(Tok t) {
    switch (t) {
    case Tok::Float: return BaseType::Float;
    case Tok::String: return BaseType::String;
    case Tok::Color: return BaseType::Color;
    case Tok::Point: return BaseType::Point;
    case Tok::Vector: return BaseType::Vector;
    case Tok::Normal: return BaseType::Normal;
    case Tok::Matrix: return BaseType::Matrix;
    default: return BaseType::Void;
    }
}

bool is_shader_keyword(Tok t) {
    return t == Tok::Surface || t == Tok::Displacement || t == Tok::Light || t == Tok::Volume || t == Tok::Imager;
}

class Parser {
public:
    Parser(const std::vector<Token>& toks, Diagnostics& diags, Dialect dialect)
        : t_(toks), diags_(diags), dialect_(dialect) {}

    TranslationUnit run() {
        while (cur().kind != Tok::End && !diags_.too_many_errors()) {
            try {
                top_level();
            } catch (SyntaxError&) {
                recover_top_level();
            }
        }
        return std::move(unit_);
    }

private:
    const std::vector<Token>& t_;
    Diagnostics& diags_;
    Dialect dialect_;
    bool warned_increment_ = false;  // once a file
    bool in_statement_expression_ = false;
    std::vector<const Expr*> increments_;  // `i++` made in the statement_expression being parsed
    size_t p_ = 0;
    int depth_ = 0;
    int function_level_ = 0;
    TranslationUnit unit_;

    const Token& cur() const { return t_[p_]; }
    const Token& ahead(size_t k) const { return t_[std::min(p_ + k, t_.size() - 1)]; }
    bool at(Tok k) const { return cur().kind == k; }
    const Token& advance() {
        const Token& tok = t_[p_];
        if (p_ + 1 < t_.size()) ++p_;
        return tok;
    }
    bool accept(Tok k) {
        if (!at(k)) return false;
        advance();
        return true;
    }

    [[noreturn]] void fail(const std::string& message, SourceLoc loc) {
        diags_.error(loc, message);
        throw SyntaxError{};
    }
    // A missing token is reported where it belongs: just after the previous
    // token when the next one starts a later line (a forgotten ';').
    [[noreturn]] void expected(const std::string& what) {
        if (p_ > 0 && t_[p_ - 1].end.line < cur().loc.line)
            fail(fmt::format("expected {} at the end of the line", what), t_[p_ - 1].end);
        fail(fmt::format("expected {} before {}", what, found()), cur().loc);
    }
    std::string found() const {
        const Token& tok = cur();
        switch (tok.kind) {
        case Tok::Identifier: return fmt::format("'{}'", tok.text);
        case Tok::Number: return fmt::format("'{}'", tok.text);
        case Tok::StringLit: return "string";
        default: return describe(tok.kind);
        }
    }
    // The ';' that ends a statement. A missing one at the end of a line is
    // reported and taken as written, so that the next line still gets checked.
    void expect_semicolon(const char* what) {
        if (accept(Tok::Semicolon)) return;
        if (p_ > 0 && t_[p_ - 1].end.line < cur().loc.line) {
            diags_.error(t_[p_ - 1].end, fmt::format("expected ';' {} at the end of the line", what));
            return;
        }
        expected(fmt::format("';' {}", what));
    }

    const Token& expect(Tok k) {
        if (!at(k)) expected(describe(k));
        return advance();
    }
    std::string expect_identifier(const char* what) {
        if (!at(Tok::Identifier)) {
            if (cur().kind >= Tok::Float && cur().kind <= Tok::Gather)
                fail(fmt::format("'{}' is a keyword and cannot be used as {}", cur().text, what), cur().loc);
            expected(what);
        }
        return advance().text;
    }

    struct DepthGuard {
        Parser& p;
        explicit DepthGuard(Parser& parser) : p(parser) {
            if (++p.depth_ > kMaxDepth) p.fail("nesting too deep", p.cur().loc);
        }
        ~DepthGuard() { --p.depth_; }
    };

    // ---- recovery ----------------------------------------------------------

    // Skips the rest of a broken definition: past its body, or to a shader
    // keyword outside any parentheses or braces.
    void recover_top_level() {
        int parens = 0, braces = 0;
        while (!at(Tok::End)) {
            if (parens == 0 && braces == 0 && is_shader_keyword(cur().kind) && ahead(1).kind == Tok::Identifier) return;
            if (at(Tok::LParen)) ++parens;
            else if (at(Tok::RParen)) parens = std::max(0, parens - 1);
            else if (at(Tok::LBrace)) ++braces;
            else if (at(Tok::RBrace) && --braces <= 0) {
                advance();
                return;
            }
            advance();
        }
    }

    // Skips past the end of the broken statement: its ';', or a whole
    // braced block that starts within it, stopping before a closing '}'.
    void recover_statement() {
        int depth = 0;
        while (!at(Tok::End)) {
            if (at(Tok::LBrace)) ++depth;
            else if (at(Tok::RBrace)) {
                if (depth == 0) return;
                if (--depth == 0) {
                    advance();
                    return;
                }
            } else if (at(Tok::Semicolon) && depth == 0) {
                advance();
                return;
            }
            advance();
        }
    }

    // ---- top level ---------------------------------------------------------

    void top_level() {
        if (is_shader_keyword(cur().kind)) return shader();
        if (at(Tok::Identifier) && ahead(1).kind == Tok::Identifier && ahead(2).kind == Tok::LParen) {
            // `Surface foo(...)`: the language is case-sensitive.
            fail(fmt::format("unknown shader type '{}' (shader types are surface, displacement, light, volume "
                             "and imager; the language is case-sensitive)",
                             cur().text),
                 cur().loc);
        }
        if (is_type_keyword(cur().kind) || (at(Tok::Identifier) && ahead(1).kind == Tok::LParen)) {
            unit_.file_functions.push_back(function_definition());
            return;
        }
        expected("a shader or function definition");
    }

    void shader() {
        auto s = std::make_unique<ShaderDecl>();
        s->loc = cur().loc;
        Tok kind = advance().kind;
        s->type = kind == Tok::Surface ? ShaderType::Surface
                  : kind == Tok::Displacement ? ShaderType::Displacement
                  : kind == Tok::Light ? ShaderType::Light
                  : kind == Tok::Volume ? ShaderType::Volume
                                        : ShaderType::Imager;
        s->name = expect_identifier("a shader name");
        s->functions_before = unit_.file_functions.size();
        expect(Tok::LParen);
        formals(s->params, VarKind::Param);
        expect(Tok::RParen);
        ++function_level_;
        s->body = block();
        --function_level_;
        unit_.shaders.push_back(std::move(s));
    }

    // formals: formal { ; formal } [;] where formal is
    //   [output] [uniform|varying] type [space] name [[N]] [= expr] {, name [[N]] [= expr]}
    // A broken formal is skipped to the next ';' or ')' so that the rest of
    // the list (and the body) is still checked.
    void formals(std::vector<VarDeclPtr>& out, VarKind kind) {
        while (!at(Tok::RParen) && !at(Tok::End)) {
            // An empty formal, `;;`: a macro of parameters that ends with its
            // own ';' followed by the writer's (PRMan accepts it).
            if (dialect_.lenient() && accept(Tok::Semicolon)) continue;
            try {
                bool separated = formal_group(out, kind);
                if (accept(Tok::Semicolon) || separated) continue;
                if (!at(Tok::RParen)) expected("';' or ')' after a formal");
            } catch (SyntaxError&) {
                while (!at(Tok::RParen) && !at(Tok::Semicolon) && !at(Tok::End) && !at(Tok::LBrace)) advance();
                if (at(Tok::LBrace)) return;
                accept(Tok::Semicolon);
            }
        }
    }

    bool starts_formal(size_t k) const {
        Tok t = ahead(k).kind;
        return (is_type_keyword(t) && t != Tok::Void) || t == Tok::Output || t == Tok::Uniform || t == Tok::Varying;
    }

    // One group of formals sharing a type. Returns true when it ended at a
    // `, type` that should have been `; type` (reported; the caller goes on
    // with the next group as if the ';' were there).
    bool formal_group(std::vector<VarDeclPtr>& out, VarKind kind) {
        bool output = false;
        if (accept(Tok::Output)) output = true;
        Storage storage = kind == VarKind::Param ? Storage::Uniform : Storage::Varying;
        bool storage_written = false;
        if (at(Tok::Uniform) || at(Tok::Varying)) {
            storage = advance().kind == Tok::Uniform ? Storage::Uniform : Storage::Varying;
            storage_written = true;
        }
        if (accept(Tok::Output)) output = true;
        TypeDesc type = kErrorType;
        if (is_type_keyword(cur().kind) && !at(Tok::Void)) {
            type = TypeDesc(keyword_type(advance().kind));
        } else if (at(Tok::Identifier)) {
            // Declare it all the same, so that its uses say nothing more.
            diags_.error(cur().loc, fmt::format("{} '{}' declared without a type",
                                                kind == VarKind::Param ? "parameter" : "formal", cur().text));
        } else {
            expected("a type");
        }
        while (true) {
            auto v = std::make_unique<VarDecl>();
            v->kind = kind;
            v->output = output;
            v->storage = storage;
            v->storage_written = storage_written;
            v->loc = cur().loc;
            v->name = expect_identifier("a parameter name");
            v->type = type;
            v->level = function_level_;
            if (accept(Tok::LBracket) && !is_error(type)) v->type.arraylen = array_length(kind != VarKind::Param);
            if (accept(Tok::Assign)) {
                if (at(Tok::LBrace)) {
                    v->init = brace_list();
                    v->init_is_list = true;
                } else v->init = expression();
            }
            out.push_back(std::move(v));
            if (!at(Tok::Comma)) return false;
            if (starts_formal(1)) {
                // C's habit, `float a, float b`, which Aqsis and Pixie accept.
                if (dialect_.strict) diags_.error(cur().loc, "formals of different types are separated by ';', not ','");
                advance();
                return true;
            }
            advance();
        }
    }

    // After '[': a positive constant length and ']'; `[]` when allowed. A
    // local `[]` is PRMan 14's resizable array (docs/dialect.md), which
    // -std=ri32 refuses with a message that names it.
    int array_length(bool allow_unsized, bool local = false) {
        if (accept(Tok::RBracket)) {
            if (!allow_unsized)
                fail(local ? "a local array needs a length under -std=ri32: resizable arrays ('type name[]' grown "
                             "with push() or resize(), as PRMan 14 has them) are not RI 3.2"
                           : "an array here needs a length",
                     ahead(0).loc);
            return -1;
        }
        const Token& n = cur();
        double len = 0;
        std::string text = n.text;
        bool expression_length = false;
        if (at(Tok::Number) && ahead(1).kind == Tok::RBracket) {
            len = advance().number;
        } else {
            // `[(1+1+1)]`, `[MAXLIGHTS*2]`: C takes a constant expression
            // here, and so did the compilers these shaders were written
            // for; RI 3.2's grammar has a number.
            bool starts_arithmetic = at(Tok::Number) || at(Tok::LParen) || at(Tok::Minus) || at(Tok::Plus) ||
                                     at(Tok::Identifier);
            if (dialect_.strict || !starts_arithmetic) expected("an array length");
            ExprPtr e = expression();
            std::optional<double> value = constant_number(*e);
            if (!value) fail("an array length must be a number, or arithmetic on numbers", n.loc);
            len = *value;
            text = fmt::format("{}", len);
            expression_length = true;
        }
        expect(Tok::RBracket);
        len = std::floor(len);
        if (!(len >= 1) || len > 1e6) fail(fmt::format("array length must be a positive number, not {}", text), n.loc);
        if (expression_length)
            diags_.warning(n.loc, "an array length given as arithmetic on numbers: RI 3.2 wants a number "
                                  "(-std=ri32 rejects this)");
        return int(len);
    }

    // The value of arithmetic on number literals (+ - * / and signs), or
    // nothing when `e` is anything else.
    static std::optional<double> constant_number(const Expr& e) {
        if (e.kind == ExprKind::Number) return e.number;
        if (e.kind == ExprKind::Unary && (e.op == '-' || e.op == '+')) {
            std::optional<double> a = constant_number(*e.args[0]);
            if (a && e.op == '-') *a = -*a;
            return a;
        }
        if (e.kind != ExprKind::Binary) return std::nullopt;
        std::optional<double> a = constant_number(*e.args[0]), b = constant_number(*e.args[1]);
        if (!a || !b) return std::nullopt;
        switch (e.binop) {
        case BinOp::Add: return *a + *b;
        case BinOp::Sub: return *a - *b;
        case BinOp::Mul: return *a * *b;
        case BinOp::Div: return *b != 0 ? std::optional<double>(*a / *b) : std::nullopt;
        default: return std::nullopt;
        }
    }

    ExprPtr brace_list() {
        auto e = std::make_unique<Expr>(ExprKind::Tuple, cur().loc);
        expect(Tok::LBrace);
        if (!at(Tok::RBrace)) {
            do e->args.push_back(expression());
            while (accept(Tok::Comma));
        }
        expect(Tok::RBrace);
        return e;
    }

    // [type] name ( formals ) { body }
    FunctionDecl* function_definition() {
        auto f = std::make_unique<FunctionDecl>();
        f->loc = cur().loc;
        f->result = TypeDesc(BaseType::Void);
        if (at(Tok::Uniform) || at(Tok::Varying)) {
            f->result_storage = advance().kind == Tok::Uniform ? Storage::Uniform : Storage::Varying;
            f->result_storage_written = true;
        }
        if (is_type_keyword(cur().kind)) f->result = TypeDesc(keyword_type(advance().kind));
        f->loc = cur().loc;
        size_t first_token = p_;
        f->name = expect_identifier("a function name");
        f->level = function_level_;
        expect(Tok::LParen);
        formals(f->formals, VarKind::FunctionFormal);
        expect(Tok::RParen);
        ++function_level_;
        for (auto& formal : f->formals) formal->level = function_level_;
        f->body = block();
        --function_level_;
        for (size_t k = first_token; k < p_; ++k) f->tokens += fmt::format("{}:{} ", int(t_[k].kind), t_[k].text);
        FunctionDecl* raw = f.get();
        unit_.functions.push_back(std::move(f));
        return raw;
    }

    // ---- statements --------------------------------------------------------

    StmtPtr block() {
        DepthGuard guard(*this);
        auto b = std::make_unique<Stmt>(StmtKind::Block, cur().loc);
        expect(Tok::LBrace);
        while (!at(Tok::RBrace) && !at(Tok::End) && !diags_.too_many_errors()) {
            try {
                b->body.push_back(statement());
            } catch (SyntaxError&) {
                recover_statement();
            }
        }
        if (at(Tok::End) && !diags_.too_many_errors()) {
            // Said where the file ends, and where the block began, as clang
            // does: the '}' may be missing anywhere in between. The blocks
            // around this one end there too, on the same line, so they say
            // nothing more.
            diags_.error(cur().loc, "expected '}' at the end of the file");
            diags_.note(b->loc, "to match this '{'");
            throw SyntaxError{};
        }
        expect(Tok::RBrace);
        return b;
    }

    bool starts_declaration() const {
        if (at(Tok::Extern) || at(Tok::Uniform) || at(Tok::Varying) || at(Tok::Output)) return true;
        // `float color = 1` is a declaration with a bad name, not a cast.
        Tok next = ahead(1).kind;
        return is_type_keyword(cur().kind) &&
               (next == Tok::Identifier || (next >= Tok::Float && next <= Tok::Gather && next != Tok::LParen));
    }

    // `name ( ... ) {` at statement level is a nested function without a type.
    bool starts_untyped_function() const {
        if (!at(Tok::Identifier) || ahead(1).kind != Tok::LParen) return false;
        int depth = 0;
        for (size_t k = 1; p_ + k < t_.size(); ++k) {
            Tok tk = ahead(k).kind;
            if (tk == Tok::LParen) ++depth;
            else if (tk == Tok::RParen && --depth == 0) return ahead(k + 1).kind == Tok::LBrace;
            else if (tk == Tok::End || tk == Tok::Semicolon || tk == Tok::LBrace) return false;
        }
        return false;
    }

    StmtPtr statement() {
        DepthGuard guard(*this);
        SourceLoc loc = cur().loc;
        switch (cur().kind) {
        case Tok::LBrace: return block();
        case Tok::Semicolon: advance(); return std::make_unique<Stmt>(StmtKind::Empty, loc);
        case Tok::If: return if_statement();
        case Tok::While: {
            advance();
            auto s = std::make_unique<Stmt>(StmtKind::While, loc);
            expect(Tok::LParen);
            s->expr = expression();
            expect(Tok::RParen);
            s->body.push_back(statement());
            return s;
        }
        case Tok::For: return for_statement();
        case Tok::Break: case Tok::Continue: return break_continue();
        case Tok::Return: {
            advance();
            auto s = std::make_unique<Stmt>(StmtKind::Return, loc);
            if (!at(Tok::Semicolon)) s->expr = expression();
            expect(Tok::Semicolon);
            return s;
        }
        case Tok::Illuminance: return light_block(StmtKind::Illuminance);
        case Tok::Illuminate: return light_block(StmtKind::Illuminate);
        case Tok::Solar: return light_block(StmtKind::Solar);
        case Tok::Gather: return light_block(StmtKind::Gather);
        default: break;
        }
        if ((is_type_keyword(cur().kind) && ahead(1).kind == Tok::Identifier && ahead(2).kind == Tok::LParen) ||
            ((at(Tok::Uniform) || at(Tok::Varying)) && is_type_keyword(ahead(1).kind) &&
             ahead(2).kind == Tok::Identifier && ahead(3).kind == Tok::LParen) ||
            starts_untyped_function()) {
            auto s = std::make_unique<Stmt>(StmtKind::Function, loc);
            s->function = function_definition();
            return s;
        }
        if (starts_declaration()) return declaration();
        auto s = std::make_unique<Stmt>(StmtKind::Expr, loc);
        s->expr = statement_expression();
        expect_semicolon("after the expression");
        return s;
    }

    // An expression whose value is not used (a statement, a for loop's
    // initializer or step): there the dialect takes C's `i++`, `++i`, `i--`
    // and `--i` as `i += 1` and `i -= 1` (the lexer makes their tokens only
    // where a pair cannot be two signs, and under -std=ri32 never).
    ExprPtr statement_expression() {
        if (at(Tok::Increment) || at(Tok::Decrement)) {
            const Token& pair = advance();
            return increment(postfix(), pair);
        }
        if (ExprPtr e = signs_as_increment()) return e;
        // Expressions hold no statements, so these never nest. The flag is
        // cleared even when a syntax error unwinds the expression.
        increments_.clear();
        struct StatementScope {
            bool& flag;
            explicit StatementScope(bool& f) : flag(f) { flag = true; }
            ~StatementScope() { flag = false; }
        };
        ExprPtr e;
        {
            StatementScope scope(in_statement_expression_);
            e = expression();
        }
        for (const Expr* inc : increments_)
            if (inc != e.get()) diags_.error(inc->loc, increment_used_as_value(inc->op));
        increments_.clear();
        return e;
    }

    // `++i` where the lexer saw two signs (after `if (...)`, `else`, ...):
    // at the start of a statement `+ +i` would compute nothing, so written
    // without a space it can only mean the increment.
    ExprPtr signs_as_increment() {
        bool pair = (at(Tok::Plus) || at(Tok::Minus)) && ahead(1).kind == cur().kind &&
                    ahead(1).loc.file == cur().end.file && ahead(1).loc.line == cur().end.line &&
                    ahead(1).loc.col == cur().end.col &&
                    ahead(2).kind == Tok::Identifier;
        if (!pair) return nullptr;
        Token merged = cur();
        merged.kind = at(Tok::Plus) ? Tok::Increment : Tok::Decrement;
        merged.text += merged.text;
        if (dialect_.strict) fail(increment_not_in_ri32(merged.text), merged.loc);
        advance();
        advance();
        return increment(postfix(), merged);
    }

    static std::string increment_used_as_value(char op) {
        return fmt::format("'{0}{0}' is taken only as a statement or a for loop's step, where its value is not used; "
                           "write '{0}= 1' before or after this expression",
                           op);
    }

    ExprPtr increment(ExprPtr target, const Token& pair) {
        if (!warned_increment_) {
            diags_.warning(pair.loc, fmt::format("'{}' is not an operator of RI 3.2: taken as '{}= 1', as C and later "
                                                 "versions have it (-std=ri32 rejects this)",
                                                 pair.text, pair.text[0]));
            warned_increment_ = true;
        }
        auto e = std::make_unique<Expr>(ExprKind::Assign, pair.loc);
        e->op = pair.text[0];
        e->args.push_back(std::move(target));
        auto one = std::make_unique<Expr>(ExprKind::Number, pair.loc);
        one->number = 1;
        e->args.push_back(std::move(one));
        return e;
    }

    StmtPtr if_statement() {
        auto s = std::make_unique<Stmt>(StmtKind::If, cur().loc);
        advance();
        expect(Tok::LParen);
        s->expr = expression();
        expect(Tok::RParen);
        s->body.push_back(statement());
        if (accept(Tok::Else)) s->body.push_back(statement());
        return s;
    }

    StmtPtr for_statement() {
        auto s = std::make_unique<Stmt>(StmtKind::For, cur().loc);
        advance();
        expect(Tok::LParen);
        // `for (float i = 0; ...)`, as later versions and C allow: the
        // declaration goes in a block around the loop, so that the variable
        // is the loop's own.
        StmtPtr scope;
        if (starts_declaration() && dialect_.lenient()) {
            scope = std::make_unique<Stmt>(StmtKind::Block, s->loc);
            SourceLoc at = cur().loc;
            scope->body.push_back(declaration());
            diags_.warning(at, "a for loop's initializer declares a variable; it is local to the loop, as in later "
                               "versions (-std=ri32 rejects this)");
        } else {
            if (starts_declaration())
                fail("a for loop's initializer cannot declare a variable; declare it before the loop", cur().loc);
            if (!at(Tok::Semicolon)) s->init = statement_expression();
            expect(Tok::Semicolon);
        }
        if (!at(Tok::Semicolon)) s->expr = expression();
        else fail("a for loop needs a condition", cur().loc);
        expect(Tok::Semicolon);
        if (!at(Tok::RParen)) s->step = statement_expression();
        expect(Tok::RParen);
        s->body.push_back(statement());
        if (!scope) return s;
        scope->body.push_back(std::move(s));
        return scope;
    }

    StmtPtr break_continue() {
        bool is_break = at(Tok::Break);
        auto s = std::make_unique<Stmt>(is_break ? StmtKind::Break : StmtKind::Continue, cur().loc);
        advance();
        if (at(Tok::Number)) {
            const Token& n = advance();
            if (n.number < 1 || n.number != std::floor(n.number) || n.number > 1000)
                fail(fmt::format("'{}' needs a whole number of loops of at least 1, not {}",
                                 is_break ? "break" : "continue", n.text),
                     n.loc);
            s->count = int(n.number);
        }
        expect(Tok::Semicolon);
        return s;
    }

    StmtPtr light_block(StmtKind kind) {
        auto s = std::make_unique<Stmt>(kind, cur().loc);
        advance();
        expect(Tok::LParen);
        if (!at(Tok::RParen)) {
            do s->args.push_back(expression());
            while (accept(Tok::Comma));
        }
        expect(Tok::RParen);
        s->body.push_back(statement());
        if (kind == StmtKind::Gather && accept(Tok::Else)) s->body.push_back(statement());
        return s;
    }

    // [extern] [uniform|varying] type name [[N]] [= init] {, name ...} ;
    StmtPtr declaration() {
        auto s = std::make_unique<Stmt>(StmtKind::Decl, cur().loc);
        bool is_extern = accept(Tok::Extern);
        if (at(Tok::Output)) fail("'output' is allowed only on shader parameters and function formals", cur().loc);
        Storage storage = Storage::Varying;
        bool storage_written = false;
        if (at(Tok::Uniform) || at(Tok::Varying)) {
            storage = advance().kind == Tok::Uniform ? Storage::Uniform : Storage::Varying;
            storage_written = true;
        }
        if (!is_extern && accept(Tok::Extern)) is_extern = true;
        if (!is_type_keyword(cur().kind) || at(Tok::Void)) expected("a type");
        BaseType base = keyword_type(advance().kind);
        while (true) {
            auto v = std::make_unique<VarDecl>();
            v->kind = VarKind::Local;
            v->loc = cur().loc;
            v->name = expect_identifier("a variable name");
            v->type = TypeDesc(base);
            v->storage = storage;
            v->storage_written = storage_written;
            v->is_extern = is_extern;
            v->level = function_level_;
            try {
                if (accept(Tok::LBracket)) v->type.arraylen = array_length(is_extern || dialect_.lenient(), true);
                if (accept(Tok::Assign)) {
                    if (is_extern) fail("an extern declaration cannot have an initializer", v->loc);
                    if (at(Tok::LBrace)) {
                        v->init = brace_list();
                        v->init_is_list = true;
                    } else v->init = expression();
                }
                s->decls.push_back(std::move(v));
                if (!accept(Tok::Comma)) break;
            } catch (SyntaxError&) {
                // Keep the variable, so that its uses say nothing more.
                v->type = kErrorType;
                v->init.reset();
                s->decls.push_back(std::move(v));
                skip_to_declaration_end();
                return s;
            }
        }
        try {
            expect_semicolon("after the declaration");
        } catch (SyntaxError&) {
            // The variables are declared; what follows them is skipped.
            skip_to_declaration_end();
        }
        return s;
    }

    // After a broken initializer: past the ';' that ends the declaration.
    void skip_to_declaration_end() {
        int depth = 0;
        while (!at(Tok::End)) {
            if (at(Tok::LParen) || at(Tok::LBrace)) ++depth;
            if ((at(Tok::RParen) || at(Tok::RBrace)) && --depth < 0) return;
            if (at(Tok::Semicolon) && depth <= 0) {
                advance();
                return;
            }
            advance();
        }
    }

    // ---- expressions -------------------------------------------------------

    ExprPtr expression() {
        DepthGuard guard(*this);
        return assignment();
    }

    ExprPtr assignment() {
        ExprPtr lhs = ternary();
        char op = 0;
        switch (cur().kind) {
        case Tok::Assign: op = '='; break;
        case Tok::PlusAssign: op = '+'; break;
        case Tok::MinusAssign: op = '-'; break;
        case Tok::StarAssign: op = '*'; break;
        case Tok::SlashAssign: op = '/'; break;
        default: return lhs;
        }
        auto e = std::make_unique<Expr>(ExprKind::Assign, cur().loc);
        advance();
        e->op = op;
        e->args.push_back(std::move(lhs));
        DepthGuard guard(*this);
        e->args.push_back(assignment());
        return e;
    }

    ExprPtr ternary() {
        ExprPtr c = binary(0);
        if (!at(Tok::Question)) return c;
        auto e = std::make_unique<Expr>(ExprKind::Ternary, cur().loc);
        advance();
        DepthGuard guard(*this);
        e->args.push_back(std::move(c));
        e->args.push_back(assignment());
        expect(Tok::Colon);
        e->args.push_back(assignment());
        return e;
    }

    // Binary levels, loosest first: || && relations + - ^ * / .
    static int level_of(Tok t, BinOp& op) {
        switch (t) {
        case Tok::OrOr: op = BinOp::Or; return 0;
        case Tok::AndAnd: op = BinOp::And; return 1;
        case Tok::Less: op = BinOp::Lt; return 2;
        case Tok::LessEq: op = BinOp::Le; return 2;
        case Tok::Greater: op = BinOp::Gt; return 2;
        case Tok::GreaterEq: op = BinOp::Ge; return 2;
        case Tok::EqEq: op = BinOp::Eq; return 2;
        case Tok::NotEq: op = BinOp::Ne; return 2;
        case Tok::Plus: op = BinOp::Add; return 3;
        case Tok::Minus: op = BinOp::Sub; return 3;
        case Tok::Caret: op = BinOp::Cross; return 4;
        case Tok::Star: op = BinOp::Mul; return 5;
        case Tok::Slash: op = BinOp::Div; return 5;
        case Tok::Dot: op = BinOp::Dot; return 6;
        default: return -1;
        }
    }
    static constexpr int kUnaryLevel = 7;

    ExprPtr binary(int level) {
        if (level == kUnaryLevel) return unary();
        ExprPtr lhs = binary(level + 1);
        BinOp op = BinOp::Add;
        while (level_of(cur().kind, op) == level) {
            auto e = std::make_unique<Expr>(ExprKind::Binary, cur().loc);
            advance();
            e->binop = op;
            e->args.push_back(std::move(lhs));
            e->args.push_back(binary(level + 1));
            lhs = std::move(e);
        }
        return lhs;
    }

    ExprPtr unary() {
        DepthGuard guard(*this);
        if (at(Tok::Minus) || at(Tok::Not) || at(Tok::Plus)) {
            auto e = std::make_unique<Expr>(ExprKind::Unary, cur().loc);
            e->op = advance().kind == Tok::Minus ? '-' : t_[p_ - 1].kind == Tok::Not ? '!' : '+';
            e->args.push_back(unary());
            return e;
        }
        if (is_type_keyword(cur().kind) && !at(Tok::Void)) {
            // A typecast: type ["space"] expression.
            auto e = std::make_unique<Expr>(ExprKind::Cast, cur().loc);
            e->cast_type = TypeDesc(keyword_type(advance().kind));
            if (at(Tok::StringLit)) {
                if (e->cast_type.is_float() || e->cast_type.is_string())
                    fail(fmt::format("a {} cast takes no space name", e->cast_type.name()), cur().loc);
                e->text = advance().text;
            }
            e->args.push_back(unary());
            return e;
        }
        return postfix();
    }

    ExprPtr postfix() {
        ExprPtr e = primary();
        while (at(Tok::LBracket)) {
            auto idx = std::make_unique<Expr>(ExprKind::Index, cur().loc);
            advance();
            idx->args.push_back(std::move(e));
            idx->args.push_back(expression());
            expect(Tok::RBracket);
            e = std::move(idx);
        }
        if (at(Tok::Increment) || at(Tok::Decrement)) {
            if (!in_statement_expression_) fail(increment_used_as_value(cur().text[0]), cur().loc);
            e = increment(std::move(e), advance());
            increments_.push_back(e.get());  // statement_expression checks that it is the statement
        }
        return e;
    }

    ExprPtr primary() {
        SourceLoc loc = cur().loc;
        switch (cur().kind) {
        case Tok::Number: {
            auto e = std::make_unique<Expr>(ExprKind::Number, loc);
            e->number = advance().number;
            return e;
        }
        case Tok::StringLit: {
            auto e = std::make_unique<Expr>(ExprKind::String, loc);
            // Adjacent literals concatenate, as in C.
            while (at(Tok::StringLit)) e->text += advance().text;
            return e;
        }
        case Tok::Surface: case Tok::Displacement: case Tok::Light: case Tok::Volume: case Tok::Imager:
            // surface("param", var) and friends: message passing, named like shader types.
            if (ahead(1).kind != Tok::LParen) break;
            [[fallthrough]];
        case Tok::Identifier: {
            std::string name = advance().text;
            if (at(Tok::LParen)) return call(std::move(name), loc);
            auto e = std::make_unique<Expr>(ExprKind::Name, loc);
            e->text = std::move(name);
            return e;
        }
        case Tok::LParen: {
            advance();
            ExprPtr first = expression();
            if (accept(Tok::RParen)) return first;
            auto t = std::make_unique<Expr>(ExprKind::Tuple, loc);
            t->args.push_back(std::move(first));
            while (accept(Tok::Comma)) t->args.push_back(expression());
            expect(Tok::RParen);
            if (t->args.size() != 3 && t->args.size() != 16)
                fail(fmt::format("a parenthesized list needs 3 values (a triple) or 16 (a matrix), not {}",
                                 t->args.size()),
                     loc);
            return t;
        }
        default: break;
        }
        // Names that are keywords but also builtins in other languages read
        // badly as "expected expression before 'surface'"; say what it is.
        expected("an expression");
    }

    ExprPtr call(std::string name, SourceLoc loc) {
        auto e = std::make_unique<Expr>(ExprKind::Call, loc);
        e->text = std::move(name);
        expect(Tok::LParen);
        if (!at(Tok::RParen)) {
            do e->args.push_back(expression());
            while (accept(Tok::Comma));
        }
        if (!at(Tok::RParen)) expected("')'");
        advance();
        return e;
    }
};

}  // namespace

TranslationUnit parse(const std::vector<Token>& tokens, Diagnostics& diags, Dialect dialect) {
    return Parser(tokens, diags, dialect).run();
}

}  // namespace sheen
