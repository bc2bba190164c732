// String kernels: concat, format, printf and match (§15.5 of RI 3.2, section
// 7.3 of the reference). Numerics and edge cases: docs/numerics/string.md.
#include "kernel_table.h"

#include <regex.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

namespace sheen {

namespace {

// Calls f(i) for every active point, in point order.
template <class F>
void for_active(const Mask& mask, F&& f) {
    for (int i = 0; i < mask.npoints; ++i)
        if (mask.on(i)) f(i);
}

bool any_active(const Mask& mask) {
    for (int i = 0; i < mask.npoints; ++i)
        if (mask.on(i)) return true;
    return false;
}

bool all_uniform(const KernelContext& ctx, int first) {
    for (int a = first; a < ctx.nargs; ++a)
        if (ctx.arg(a).varying) return false;
    return true;
}

// Run-time errors are reported once per call, however many points hit them.
class ErrorsOnce {
public:
    void add(std::string message) {
        for (auto& m : messages_)
            if (m == message) return;
        messages_.push_back(std::move(message));
    }
    void report(const KernelContext& ctx) const {
        for (auto& m : messages_) ctx.error(m);
    }

private:
    std::vector<std::string> messages_;
};

// --- concat ---

void concat_kernel(KernelContext& ctx) {
    Arg& r = ctx.arg(0);
    auto joined = [&](int i) {
        std::string s;
        for (int a = 1; a < ctx.nargs; ++a) s += *ctx.arg(a).str(i);
        return intern(s);
    };
    if (!r.varying) {
        r.str(0) = joined(0);
        return;
    }
    for_active(ctx.mask, [&](int i) { r.str(i) = joined(i); });
}

// --- format and printf ---

// What kind of value a format code prints.
enum class Style : uint8_t { Real, Integer, Text };

// One conversion of a pattern: the literal text before it and its C spec.
struct Conversion {
    std::string literal;  // text before the code, %% already turned into %
    char code = 0;
    std::string spec;     // "%", the flags, width and precision, without the code letter
    std::string pad;      // "%", the '-' flag and the width: for text in place of a number
};

struct Pattern {
    std::vector<Conversion> conversions;
    std::string tail;  // text after the last conversion
    std::vector<std::string> errors;
};

Style style_of(char code) {
    switch (code) {
    case 'd': case 'i': return Style::Integer;
    case 's': return Style::Text;
    default: return Style::Real;
    }
}

bool is_code(char c) {
    return std::string_view("fcpmsdieg").find(c) != std::string_view::npos;
}

// Splits a pattern into literal text and conversions. A '%' that does not
// start a known code is kept as text and reported.
Pattern parse_pattern(const std::string& text) {
    Pattern p;
    std::string literal;
    for (size_t i = 0; i < text.size(); ++i) {
        if (text[i] != '%') {
            literal += text[i];
            continue;
        }
        if (i + 1 < text.size() && text[i + 1] == '%') {
            literal += '%';
            ++i;
            continue;
        }
        size_t j = i + 1;
        Conversion c;
        c.pad = "%";
        while (j < text.size() && std::string_view("-+ #0").find(text[j]) != std::string_view::npos) {
            if (text[j] == '-') c.pad += '-';
            ++j;
        }
        size_t width_start = j;
        while (j < text.size() && std::isdigit(static_cast<unsigned char>(text[j]))) ++j;
        c.pad += text.substr(width_start, j - width_start);
        if (j < text.size() && text[j] == '.') {
            ++j;
            while (j < text.size() && std::isdigit(static_cast<unsigned char>(text[j]))) ++j;
        }
        if (j >= text.size() || !is_code(text[j])) {
            p.errors.push_back("format: unknown conversion \"" + text.substr(i, j + 1 - i) + "\" printed as text");
            literal += text.substr(i, j + 1 - i);
            i = j;
            continue;
        }
        c.spec = text.substr(i, j - i);
        c.code = text[j];
        c.literal = std::move(literal);
        literal.clear();
        p.conversions.push_back(std::move(c));
        i = j;
    }
    p.tail = std::move(literal);
    return p;
}

template <class... T>
std::string c_format(const std::string& fmt, T... values) {
    char buf[512];
    int n = std::snprintf(buf, sizeof buf, fmt.c_str(), values...);
    if (n < int(sizeof buf)) return std::string(buf, size_t(std::max(n, 0)));
    std::string big(size_t(n) + 1, '\0');
    std::snprintf(big.data(), big.size(), fmt.c_str(), values...);
    big.resize(size_t(n));
    return big;
}

// NaN and infinities print the same on every C library ("-nan" is glibc's).
std::string non_finite(const Conversion& c, float x) {
    bool plus = c.spec.find('+') != std::string::npos;
    const char* word = std::isnan(x) ? "nan" : x < 0 ? "-inf" : plus ? "+inf" : "inf";
    return c_format(c.pad + "s", word);
}

// %d: toward zero like C's (int) cast, but defined for every finite float.
std::string integer_text(const Conversion& c, float x) {
    double t = std::trunc(double(x));
    if (std::fabs(t) < 9.2e18) return c_format(c.spec + "lld", static_cast<long long>(t));
    return c_format(c.pad + ".0f", t);  // beyond long long: every digit of the float
}

std::string number_text(const Conversion& c, float x) {
    if (!std::isfinite(x)) return non_finite(c, x);
    if (style_of(c.code) == Style::Integer) return integer_text(c, x);
    char letter = (c.code == 'e' || c.code == 'g') ? c.code : 'f';
    return c_format(c.spec + letter, double(x));
}

// The text of one argument at one point: every component (of every array
// element) in the code's style, separated by single spaces. A numeric code
// given another numeric type (%p of a float, %f of a color) prints the
// value's own components; text versus number is a mismatch.
std::string argument_text(const Conversion& c, const Arg& a, int i, ErrorsOnce& errors) {
    bool text_arg = a.type.base == BaseType::String;
    if (text_arg != (style_of(c.code) == Style::Text)) {
        errors.add("format: %" + std::string(1, c.code) + " given a " + a.type.name());
        return c_format(c.pad + "s", "<type mismatch>");
    }
    std::string out;
    for (int e = 0; e < a.elements; ++e) {
        if (text_arg) {
            out += (e ? " " : "") + c_format(c.spec + "s", a.str(i, e)->c_str());
            continue;
        }
        for (int k = 0; k < a.comps; ++k) out += (e || k ? " " : "") + number_text(c, a.at(k, i, e));
    }
    return out;
}

// Formats the pattern with the arguments from operand `first` on, at point i.
std::string format_point(const Pattern& p, const KernelContext& ctx, int first, int i, ErrorsOnce& errors) {
    std::string out;
    int nvalues = ctx.nargs - first;
    for (size_t k = 0; k < p.conversions.size(); ++k) {
        const Conversion& c = p.conversions[k];
        out += c.literal;
        if (int(k) < nvalues) out += argument_text(c, ctx.arg(first + int(k)), i, errors);
        else errors.add("format: more format codes than arguments; the missing ones print nothing");
    }
    if (int(p.conversions.size()) < nvalues) errors.add("format: more arguments than format codes");
    for (auto& e : p.errors) errors.add(e);
    return out + p.tail;
}

// Parsed patterns by string, so that a uniform pattern (or each distinct
// value of a varying one) is parsed once per call.
class PatternCache {
public:
    const Pattern& get(ustring s) {
        auto it = cache_.find(s);
        if (it == cache_.end()) it = cache_.emplace(s, parse_pattern(*s)).first;
        return it->second;
    }

private:
    std::unordered_map<ustring, Pattern> cache_;
};

// Calls emit(i, text) for each point to format: once (i = 0) when `once`.
template <class Emit>
void format_points(KernelContext& ctx, int pattern_arg, bool once, Emit&& emit) {
    PatternCache patterns;
    ErrorsOnce errors;
    const Arg& pattern = ctx.arg(pattern_arg);
    auto one = [&](int i) {
        emit(i, format_point(patterns.get(pattern.str(i)), ctx, pattern_arg + 1, i, errors));
    };
    if (once) one(0);
    else for_active(ctx.mask, one);
    errors.report(ctx);
}

void format_kernel(KernelContext& ctx) {
    Arg& r = ctx.arg(0);
    format_points(ctx, 1, !r.varying, [&](int i, const std::string& text) { r.str(i) = intern(text); });
}

void printf_kernel(KernelContext& ctx) {
    bool once = all_uniform(ctx, 0);
    if (once && !any_active(ctx.mask)) return;
    format_points(ctx, 0, once, [&](int, const std::string& text) { ctx.services->print(text); });
}

// --- match ---

// A compiled POSIX extended regular expression, or why it did not compile.
class Regex {
public:
    explicit Regex(const std::string& pattern) {
        int rc = regcomp(&re_, pattern.c_str(), REG_EXTENDED | REG_NOSUB);
        if (rc == 0) return;
        char why[256];
        regerror(rc, &re_, why, sizeof why);
        error_ = "match: invalid regular expression \"" + pattern + "\": " + why;
        compiled_ = false;
    }
    ~Regex() {
        if (compiled_) regfree(&re_);
    }
    Regex(const Regex&) = delete;
    Regex& operator=(const Regex&) = delete;

    bool compiled() const { return compiled_; }
    const std::string& error() const { return error_; }
    bool search(const std::string& subject) const { return regexec(&re_, subject.c_str(), 0, nullptr, 0) == 0; }

private:
    regex_t re_{};
    bool compiled_ = true;
    std::string error_;
};

void match_kernel(KernelContext& ctx) {
    Arg& r = ctx.arg(0);
    const Arg& pattern = ctx.arg(1);
    const Arg& subject = ctx.arg(2);
    std::unordered_map<ustring, std::unique_ptr<Regex>> compiled;
    ErrorsOnce errors;
    auto one = [&](int i) {
        auto& re = compiled[pattern.str(i)];
        if (!re) re = std::make_unique<Regex>(*pattern.str(i));
        if (!re->compiled()) errors.add(re->error());
        r.at(0, i) = re->compiled() && re->search(*subject.str(i)) ? 1.f : 0.f;
    };
    if (!r.varying) one(0);
    else for_active(ctx.mask, one);
    errors.report(ctx);
}

}  // namespace

void register_string_kernels(KernelTable& t) {
    t.add("concat", "sss*", concat_kernel);
    t.add("format", "ss*", format_kernel);
    t.add("printf", "s*", printf_kernel);
    t.add("match", "fss", match_kernel);
}

}  // namespace sheen
