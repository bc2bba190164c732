#include "registry.h"

#include <gtest/gtest.h>

#include <ostream>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace sheen {

// Failure messages show "point[3]" rather than the bytes of a TypeDesc.
// Internal linkage keeps it out of other test files; ADL still finds it.
static void PrintTo(const TypeDesc& t, std::ostream* os) { *os << t.name(); }

namespace {

// --- parse_prototype: one test per syntax form ---

TEST(ParsePrototype, NameResultAndSingleParams) {
    std::string name;
    BuiltinSignature sig = parse_prototype("color noise(point p, float t)", &name);
    EXPECT_EQ(name, "noise");
    EXPECT_EQ(sig.result, TypeDesc(BaseType::Color));
    EXPECT_EQ(sig.prototype, "color noise(point p, float t)");
    EXPECT_EQ(sig.flags, kNoFlags);
    ASSERT_EQ(sig.params.size(), 2u);
    EXPECT_EQ(sig.params[0].kind, ParamKind::Single);
    EXPECT_EQ(sig.params[0].type, TypeDesc(BaseType::Point));
    EXPECT_EQ(sig.params[0].name, "p");
    EXPECT_FALSE(sig.params[0].output);
    EXPECT_FALSE(sig.params[0].uniform_only);
    EXPECT_EQ(sig.params[1].type, TypeDesc(BaseType::Float));
    EXPECT_EQ(sig.params[1].name, "t");
}

TEST(ParsePrototype, EveryTypeName) {
    BuiltinSignature sig = parse_prototype(
        "void f(float a, string b, color c, point d, vector e, normal g, matrix h)", nullptr);
    EXPECT_TRUE(sig.result.is_void());
    const BaseType expected[] = {BaseType::Float,  BaseType::String, BaseType::Color, BaseType::Point,
                                 BaseType::Vector, BaseType::Normal, BaseType::Matrix};
    ASSERT_EQ(sig.params.size(), std::size(expected));
    for (size_t i = 0; i < sig.params.size(); ++i) EXPECT_EQ(sig.params[i].type, TypeDesc(expected[i])) << i;
    EXPECT_EQ(parse_prototype("matrix f()", nullptr).result, TypeDesc(BaseType::Matrix));
    EXPECT_EQ(parse_prototype("string f()", nullptr).result, TypeDesc(BaseType::String));
}

TEST(ParsePrototype, NoParamsAndFreeWhitespace) {
    std::string name;
    BuiltinSignature sig = parse_prototype("  color\tambient (\n)  ", &name);
    EXPECT_EQ(name, "ambient");
    EXPECT_EQ(sig.result, TypeDesc(BaseType::Color));
    EXPECT_TRUE(sig.params.empty());
}

TEST(ParsePrototype, OutputAndUniform) {
    BuiltinSignature sig =
        parse_prototype("void f(output float a, uniform float b, output uniform point c, float d)", nullptr);
    ASSERT_EQ(sig.params.size(), 4u);
    EXPECT_TRUE(sig.params[0].output);
    EXPECT_FALSE(sig.params[0].uniform_only);
    EXPECT_FALSE(sig.params[1].output);
    EXPECT_TRUE(sig.params[1].uniform_only);
    EXPECT_TRUE(sig.params[2].output);
    EXPECT_TRUE(sig.params[2].uniform_only);
    EXPECT_EQ(sig.params[2].type, TypeDesc(BaseType::Point));
    EXPECT_FALSE(sig.params[3].output);
    EXPECT_FALSE(sig.params[3].uniform_only);
}

TEST(ParsePrototype, Arrays) {
    BuiltinSignature sig = parse_prototype("float f(float a[], color b[3], string[], output point p [ 16 ])", nullptr);
    ASSERT_EQ(sig.params.size(), 4u);
    EXPECT_EQ(sig.params[0].type, TypeDesc(BaseType::Float, -1));
    EXPECT_EQ(sig.params[1].type, TypeDesc(BaseType::Color, 3));
    EXPECT_EQ(sig.params[2].type, TypeDesc(BaseType::String, -1));
    EXPECT_EQ(sig.params[2].name, "");
    EXPECT_EQ(sig.params[3].type, TypeDesc(BaseType::Point, 16));
    EXPECT_TRUE(sig.params[3].output);
}

TEST(ParsePrototype, Repeated) {
    BuiltinSignature sig = parse_prototype("float min(float a, float b, float... more)", nullptr);
    ASSERT_EQ(sig.params.size(), 3u);
    EXPECT_EQ(sig.params[1].kind, ParamKind::Single);
    EXPECT_EQ(sig.params[2].kind, ParamKind::Repeated);
    EXPECT_EQ(sig.params[2].type, TypeDesc(BaseType::Float));
    EXPECT_EQ(sig.params[2].name, "more");

    BuiltinSignature unnamed = parse_prototype("string concat(string a, string ...)", nullptr);
    ASSERT_EQ(unnamed.params.size(), 2u);
    EXPECT_EQ(unnamed.params[1].kind, ParamKind::Repeated);
    EXPECT_EQ(unnamed.params[1].type, TypeDesc(BaseType::String));
}

TEST(ParsePrototype, AnyType) {
    BuiltinSignature sig = parse_prototype("float surface(string name, output any variable)", nullptr);
    ASSERT_EQ(sig.params.size(), 2u);
    EXPECT_EQ(sig.params[1].kind, ParamKind::AnyType);
    EXPECT_TRUE(sig.params[1].output);
    EXPECT_FALSE(sig.params[1].uniform_only);
    EXPECT_EQ(sig.params[1].name, "variable");

    BuiltinSignature uniform = parse_prototype("float f(output uniform any v)", nullptr);
    EXPECT_EQ(uniform.params[0].kind, ParamKind::AnyType);
    EXPECT_TRUE(uniform.params[0].uniform_only);
}

TEST(ParsePrototype, OptionPairs) {
    BuiltinSignature sig = parse_prototype("float shadow(string name, point P, params...)", nullptr);
    ASSERT_EQ(sig.params.size(), 3u);
    EXPECT_EQ(sig.params[1].kind, ParamKind::Single);
    EXPECT_EQ(sig.params[2].kind, ParamKind::OptionPairs);
}

TEST(ParsePrototype, FormatArgs) {
    BuiltinSignature sig = parse_prototype("void printf(string pattern, args ...)", nullptr);
    ASSERT_EQ(sig.params.size(), 2u);
    EXPECT_EQ(sig.params[1].kind, ParamKind::FormatArgs);
}

TEST(ParsePrototype, KeywordsOfTheSyntaxAreOrdinaryNamesElsewhere) {
    // "params" and "args" are only special before "...".
    BuiltinSignature sig = parse_prototype("float f(float params, float args)", nullptr);
    ASSERT_EQ(sig.params.size(), 2u);
    EXPECT_EQ(sig.params[0].kind, ParamKind::Single);
    EXPECT_EQ(sig.params[0].name, "params");
}

struct Malformed {
    const char* prototype;
    const char* reason;  // a substring of the message
};

TEST(ParsePrototype, RejectsMalformedPrototypes) {
    const Malformed cases[] = {
        {"", "expected a result type"},
        {"float", "expected a function name"},
        {"float 1f()", "expected a function name"},
        {"float f", "expected '('"},
        {"float f(", "expected a parameter type"},
        {"float f(float x", "expected ',' or ')'"},
        {"float f(float x,)", "expected a parameter type"},
        {"float f(,)", "expected a parameter type"},
        {"float f(float x) junk", "unexpected text after ')'"},
        {"float f(float x);", "unexpected text after ')'"},
        {"float f(x)", "unknown type 'x'"},
        {"float f(params)", "unknown type 'params'"},
        {"float f(int i)", "unknown type 'int'"},
        {"float f(void x)", "a parameter cannot be void"},
        {"texture f()", "unknown result type 'texture'"},
        {"uniform float f()", "a result type takes no 'uniform'"},
        {"output float f()", "a result type takes no 'output'"},
        {"float[3] f()", "cannot return an array"},
        {"float float()", "'float' is a keyword"},
        {"float f(float float)", "'float' is a keyword"},
        {"float f(float output)", "'output' is a keyword"},
        {"float f(uniform output float x)", "'output' must come before 'uniform'"},
        {"float f(output)", "expected a parameter type after 'output'"},
        {"float f(float... a, float b)", "must be the last"},
        {"float f(params..., float x)", "must be the last"},
        {"float f(args..., params...)", "must be the last"},
        {"float f(float a[0])", "must be positive"},
        {"float f(float a[x])", "expected an array length"},
        {"float f(float a[-1])", "expected an array length"},
        {"float f(float a[3)", "expected ']'"},
        {"float f(float a[99999999999])", "too large"},
        {"float f(float... a[])", "can be an array"},
        {"float f(output any a[])", "can be an array"},
        {"float f(float a, float a)", "'a' is used twice"},
    };
    for (const Malformed& c : cases) {
        try {
            parse_prototype(c.prototype, nullptr);
            ADD_FAILURE() << "accepted: " << c.prototype;
        } catch (const std::invalid_argument& e) {
            std::string what = e.what();
            EXPECT_NE(what.find(c.reason), std::string::npos) << c.prototype << " -> " << what;
            EXPECT_NE(what.find('"' + std::string(c.prototype) + '"'), std::string::npos) << what;
        }
    }
}

// --- BuiltinRegistry::declare and find ---

TEST(BuiltinRegistry, DeclareGroupsSignaturesByName) {
    BuiltinRegistry r;
    r.declare("float f(float x)", kNeedsDerivatives);
    r.declare("color f(float x)");  // overload on the result alone
    r.declare("float g()");
    ASSERT_EQ(r.all().size(), 2u);
    EXPECT_EQ(r.all()[0].name, "f");
    EXPECT_EQ(r.all()[1].name, "g");
    const Builtin* f = r.find("f");
    ASSERT_NE(f, nullptr);
    ASSERT_EQ(f->signatures.size(), 2u);
    EXPECT_EQ(f->signatures[0].flags, kNeedsDerivatives);
    EXPECT_EQ(f->signatures[1].flags, kNoFlags);
    EXPECT_EQ(f->signatures[1].prototype, "color f(float x)");
    EXPECT_EQ(r.find("h"), nullptr);
}

TEST(BuiltinRegistry, RejectsDuplicateSignatures) {
    BuiltinRegistry r;
    r.declare("float f(float x)");
    // Names and qualifiers cannot tell two calls apart.
    for (const char* dup : {"float f(float y)", "float f(uniform float x)", "float f(output float x)"}) {
        try {
            r.declare(dup);
            ADD_FAILURE() << "accepted: " << dup;
        } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find("\"float f(float x)\""), std::string::npos) << e.what();
        }
    }
    EXPECT_EQ(r.find("f")->signatures.size(), 1u);
}

TEST(BuiltinRegistry, FailedDeclareLeavesRegistryUnchanged) {
    BuiltinRegistry r;
    EXPECT_THROW(r.declare("float f(bogus x)"), std::invalid_argument);
    EXPECT_EQ(r.find("f"), nullptr);
    EXPECT_TRUE(r.all().empty());
}

TEST(Builtin, AnyHas) {
    Builtin b;
    b.name = "f";
    b.signatures.resize(2);
    b.signatures[0].flags = kNeedsDerivatives;
    b.signatures[1].flags = kExtension | kTracesRays;
    EXPECT_TRUE(b.any_has(kNeedsDerivatives));
    EXPECT_TRUE(b.any_has(kTracesRays));
    EXPECT_FALSE(b.any_has(kSideEffects));
    EXPECT_TRUE(b.any_has(kSideEffects | kExtension));
    EXPECT_FALSE(Builtin{}.any_has(kExtension));
}

// --- The standard table ---

// The functions RI 3.2 defines (§15).
const std::set<std::string> kRi32Functions = {
    // §15.1
    "radians", "degrees", "sin", "asin", "cos", "acos", "tan", "atan", "pow", "exp", "sqrt", "inversesqrt",
    "log", "mod", "abs", "sign", "floor", "ceil", "round", "min", "max", "clamp", "mix", "step", "smoothstep",
    "filterstep", "spline", "Du", "Dv", "Deriv", "random", "noise", "pnoise", "cellnoise",
    // §15.2
    "xcomp", "ycomp", "zcomp", "setxcomp", "setycomp", "setzcomp", "length", "normalize", "distance",
    "ptlined", "rotate", "area", "faceforward", "reflect", "refract", "fresnel", "transform", "vtransform",
    "ntransform", "depth", "calculatenormal",
    // §15.3, §15.4, §15.5
    "comp", "setcomp", "ctransform", "determinant", "translate", "scale", "concat", "printf", "format", "match",
    // §15.6, §15.7, §15.8
    "ambient", "diffuse", "specular", "specularbrdf", "phong", "trace", "texture", "environment", "shadow",
    "textureinfo", "atmosphere", "displacement", "lightsource", "surface", "incident", "opposite", "attribute",
    "option", "rendererinfo", "shadername"};

const BuiltinRegistry& standard() { return BuiltinRegistry::standard(); }

const Builtin& get(const char* name) {
    const Builtin* b = standard().find(name);
    if (!b) throw std::runtime_error(std::string("no builtin ") + name);
    return *b;
}

// The signature of `name` whose prototype is exactly `prototype`.
const BuiltinSignature& signature(const char* name, const std::string& prototype) {
    for (const BuiltinSignature& s : get(name).signatures)
        if (s.prototype == prototype) return s;
    throw std::runtime_error("no signature " + prototype);
}

TEST(StandardRegistry, WholeTableParses) {
    ASSERT_NO_THROW(standard());
    ASSERT_FALSE(standard().all().empty());
    for (const Builtin& b : standard().all()) {
        EXPECT_FALSE(b.signatures.empty()) << b.name;
        EXPECT_EQ(standard().find(b.name), &b);
    }
}

TEST(StandardRegistry, BuiltOnce) {
    EXPECT_EQ(&BuiltinRegistry::standard(), &BuiltinRegistry::standard());
}

TEST(StandardRegistry, UnknownNamesAreNotFound) {
    EXPECT_EQ(standard().find("nosuchfunction"), nullptr);
    EXPECT_EQ(standard().find(""), nullptr);
    EXPECT_EQ(standard().find("Noise"), nullptr);  // the language is case-sensitive
    EXPECT_EQ(standard().find("PI"), nullptr);     // a constant, not a function
    EXPECT_EQ(standard().find("illuminance"), nullptr);
    // declipSurface.sl's declip comes from a plugin.
    EXPECT_EQ(standard().find("declip"), nullptr);
}

TEST(StandardRegistry, EveryRi32FunctionIsThere) {
    for (const std::string& name : kRi32Functions) {
        const Builtin* b = standard().find(name);
        ASSERT_NE(b, nullptr) << name;
        bool has_standard_form = false;
        for (const BuiltinSignature& s : b->signatures) has_standard_form |= (s.flags & kExtension) == 0;
        EXPECT_TRUE(has_standard_form) << name << " has only extension signatures";
    }
}

TEST(StandardRegistry, ExtensionsAreMarked) {
    // A function that is not in RI 3.2 is an extension in every form.
    std::set<std::string> extensions;
    for (const Builtin& b : standard().all()) {
        if (kRi32Functions.count(b.name)) continue;
        extensions.insert(b.name);
        for (const BuiltinSignature& s : b.signatures) EXPECT_TRUE(s.flags & kExtension) << s.prototype;
    }
    EXPECT_EQ(extensions, (std::set<std::string>{"areashadow", "arraylength", "bake", "bake3d", "bake3d_brdf",
                                                 "bake3d_diffuse", "bake3d_nondiffuse", "bump", "capacity",
                                                 "caustic", "clearlighting", "filterwidth", "fulltrace", "indirect",
                                                 "indirectdiffuse",
                                                 "isindirectray", "isshadowray", "occlusion", "photonmap", "pop",
                                                 "ptexture", "push", "raydepth", "rayinfo", "raylabel", "raylevel",
                                                 "rayhittest", "reserve", "resize", "subsurface", "texture3d",
                                                 "transmission", "urandom", "visibility"}));
    EXPECT_TRUE(signature("mix", "color mix(color x, color y, color alpha)").flags & kExtension);
    EXPECT_FALSE(signature("mix", "color mix(color x, color y, float alpha)").flags & kExtension);
    EXPECT_TRUE(signature("trace", "float trace(point P, vector R, params...)").flags & kExtension);
    EXPECT_FALSE(signature("trace", "color trace(point P, vector R, params...)").flags & kExtension);
    EXPECT_TRUE(signature("Du", "normal Du(normal p)").flags & kExtension);
    EXPECT_FALSE(signature("Du", "vector Du(vector p)").flags & kExtension);
}

// The result types and the argument lists of a noise-like builtin: every
// result type appears with every argument form, and nothing else.
void expect_noise_variants(const char* name, bool periodic) {
    const Builtin& b = get(name);
    ASSERT_EQ(b.signatures.size(), 16u) << name;
    const BaseType results[] = {BaseType::Float, BaseType::Color, BaseType::Point, BaseType::Vector};
    // Argument forms without the periods: (v), (u, v), (pt), (pt, t).
    const std::vector<std::vector<BaseType>> forms = {
        {BaseType::Float}, {BaseType::Float, BaseType::Float}, {BaseType::Point}, {BaseType::Point, BaseType::Float}};
    for (BaseType result : results) {
        for (const std::vector<BaseType>& form : forms) {
            int matches = 0;
            for (const BuiltinSignature& s : b.signatures) {
                size_t n = form.size() * (periodic ? 2 : 1);
                if (s.result != TypeDesc(result) || s.params.size() != n) continue;
                bool same = true;
                for (size_t i = 0; i < form.size(); ++i) same &= s.params[i].type == TypeDesc(form[i]);
                for (size_t i = form.size(); i < n; ++i) {
                    // The period of each coordinate has that coordinate's type.
                    same &= s.params[i].type == TypeDesc(form[i - form.size()]);
                    EXPECT_TRUE(s.params[i].uniform_only) << s.prototype;
                }
                for (size_t i = 0; i < form.size(); ++i) EXPECT_FALSE(s.params[i].uniform_only) << s.prototype;
                if (same) {
                    ++matches;
                    EXPECT_EQ(s.flags, kNoFlags) << s.prototype;
                }
            }
            EXPECT_EQ(matches, 1) << name << " result " << base_type_name(result) << " form of " << form.size();
        }
    }
}

TEST(StandardRegistry, NoiseVariants) {
    expect_noise_variants("noise", false);
    expect_noise_variants("cellnoise", false);
    expect_noise_variants("pnoise", true);
}

std::vector<TypeDesc> param_types(const BuiltinSignature& s) {
    std::vector<TypeDesc> types;
    for (const BuiltinParam& p : s.params) types.push_back(p.type);
    return types;
}

TEST(StandardRegistry, Ptlined) {
    const Builtin& b = get("ptlined");
    ASSERT_EQ(b.signatures.size(), 1u);
    const BuiltinSignature& s = b.signatures[0];
    EXPECT_EQ(s.result, TypeDesc(BaseType::Float));
    const TypeDesc point(BaseType::Point);
    EXPECT_EQ(param_types(s), (std::vector<TypeDesc>{point, point, point}));
    EXPECT_EQ(s.params[2].name, "Q");  // the query point is last
}

TEST(StandardRegistry, SetcompFamiliesWriteTheirFirstArgument) {
    for (const char* name : {"setxcomp", "setycomp", "setzcomp", "setcomp"}) {
        const Builtin& b = get(name);
        for (const BuiltinSignature& s : b.signatures) {
            EXPECT_TRUE(s.result.is_void()) << s.prototype;
            ASSERT_FALSE(s.params.empty());
            EXPECT_TRUE(s.params[0].output) << s.prototype;
            for (size_t i = 1; i < s.params.size(); ++i) EXPECT_FALSE(s.params[i].output) << s.prototype;
        }
    }
    EXPECT_EQ(get("setxcomp").signatures.size(), 3u);  // point, vector, normal
    EXPECT_EQ(get("setcomp").signatures.size(), 5u);   // color, matrix; the dialect's point, vector, normal
    for (const char* name : {"comp", "setcomp"})
        for (const BuiltinSignature& s : get(name).signatures)
            EXPECT_EQ(bool(s.flags & kDialectOnly), s.params[0].type.is_pointlike()) << s.prototype;
}

TEST(StandardRegistry, SpecificSignatures) {
    EXPECT_NO_THROW(signature("rotate", "point rotate(point Q, float angle, point P0, point P1)"));
    EXPECT_NO_THROW(signature("rotate", "matrix rotate(matrix m, float angle, vector axis)"));
    EXPECT_EQ(get("transform").signatures.size(), 4u);
    EXPECT_EQ(get("vtransform").signatures.size(), 4u);
    EXPECT_EQ(get("ntransform").signatures.size(), 4u);
    EXPECT_EQ(get("spline").signatures.size(), 16u);
    EXPECT_EQ(get("texture").signatures.size(), 6u);
    EXPECT_EQ(get("environment").signatures.size(), 4u);
    EXPECT_EQ(get("fresnel").signatures.size(), 2u);
    EXPECT_EQ(get("bake").signatures.size(), 10u);  // (file, s, t, value) and (file, value)
    // RI 3.2's shadow() is float; the color forms are an extension.
    for (const BuiltinSignature& s : get("shadow").signatures) {
        bool color = s.result == TypeDesc(BaseType::Color);
        EXPECT_TRUE(color || s.result == TypeDesc(BaseType::Float)) << s.prototype;
        EXPECT_EQ(color, (s.flags & kExtension) != 0) << s.prototype;
        EXPECT_EQ(s.params.back().kind, ParamKind::OptionPairs) << s.prototype;
    }
    EXPECT_EQ(get("shadow").signatures.size(), 4u);
    // texture3d writes the values of its pairs: `output params...`.
    const BuiltinParam& channels = get("texture3d").signatures.at(0).params.back();
    EXPECT_EQ(channels.kind, ParamKind::OptionPairs);
    EXPECT_TRUE(channels.output);
    EXPECT_FALSE(get("bake3d").signatures.at(0).params.back().output);
    const BuiltinSignature& spline_array =
        signature("spline", "color spline(string basis, float value, color cvals[])");
    EXPECT_EQ(spline_array.params.at(2).type, TypeDesc(BaseType::Color, -1));

    for (const char* name : {"atmosphere", "displacement", "lightsource", "surface", "incident", "opposite",
                             "attribute", "option", "rendererinfo"}) {
        const Builtin& b = get(name);
        ASSERT_EQ(b.signatures.size(), 1u) << name;
        const BuiltinSignature& s = b.signatures[0];
        EXPECT_EQ(s.result, TypeDesc(BaseType::Float)) << name;
        ASSERT_EQ(s.params.size(), 2u) << name;
        EXPECT_EQ(s.params[0].type, TypeDesc(BaseType::String)) << name;
        EXPECT_EQ(s.params[1].kind, ParamKind::AnyType) << name;
        EXPECT_TRUE(s.params[1].output) << name;
        EXPECT_TRUE(s.flags & kQueriesHost) << name;
    }

    const Builtin& hit = get("rayhittest");
    ASSERT_EQ(hit.signatures.size(), 1u);
    const BuiltinSignature& h = hit.signatures[0];
    ASSERT_EQ(h.params.size(), 5u);
    EXPECT_TRUE(h.params[2].output);
    EXPECT_EQ(h.params[2].type, TypeDesc(BaseType::Point));
    EXPECT_TRUE(h.params[3].output);
    EXPECT_EQ(h.params[3].type, TypeDesc(BaseType::Normal));

    const BuiltinSignature& info = get("textureinfo").signatures.at(0);
    EXPECT_EQ(info.params.at(2).kind, ParamKind::AnyType);
    EXPECT_TRUE(info.params.at(2).uniform_only);
}

TEST(StandardRegistry, Flags) {
    for (const char* name : {"Du", "Dv", "Deriv", "area", "calculatenormal"})
        for (const BuiltinSignature& s : get(name).signatures)
            EXPECT_TRUE(s.flags & kNeedsDerivatives) << s.prototype;
    EXPECT_TRUE(get("printf").signatures.at(0).flags & kSideEffects);
    EXPECT_FALSE(get("format").any_has(kSideEffects));
    for (const BuiltinSignature& s : get("random").signatures) {
        EXPECT_TRUE(s.flags & kNotConstant) << s.prototype;
        EXPECT_TRUE(s.flags & kAlwaysVarying) << s.prototype;
    }
    EXPECT_FALSE(get("noise").any_has(kNotConstant | kAlwaysVarying));
    EXPECT_TRUE(get("lightsource").signatures.at(0).flags & kIlluminanceOnly);
    EXPECT_FALSE(get("surface").any_has(kIlluminanceOnly));
    for (const char* name : {"ambient", "diffuse", "specular", "phong"}) {
        EXPECT_TRUE(get(name).signatures.at(0).flags & kCallsLights) << name;
        EXPECT_TRUE(get(name).signatures.at(0).flags & kAlwaysVarying) << name;
    }
    EXPECT_FALSE(get("specularbrdf").any_has(kCallsLights));
    for (const char* name : {"trace", "transmission", "rayhittest", "visibility", "rayinfo", "raylevel"})
        for (const BuiltinSignature& s : get(name).signatures) EXPECT_TRUE(s.flags & kTracesRays) << s.prototype;
    EXPECT_TRUE(signature("occlusion", "float occlusion(point P, normal N, float samples, params...)").flags &
                kTracesRays);
    EXPECT_TRUE(signature("indirectdiffuse", "color indirectdiffuse(point P, normal N, float samples, params...)").flags &
                kTracesRays);
    // 3Delight's image-based form looks an environment map up; the strict dialect lacks it.
    EXPECT_EQ(signature("indirectdiffuse", "color indirectdiffuse(string envmap, normal N, params...)").flags,
              kUsesTextures | kExtension | kDialectOnly);
    // Aqsis's map-based occlusion reads shadow maps instead.
    EXPECT_EQ(signature("occlusion", "float occlusion(string map, point P, normal N, float samples, params...)").flags,
              kUsesTextures | kNeedsDerivatives | kExtension);
    for (const BuiltinSignature& s : get("bake").signatures) {
        EXPECT_TRUE(s.flags & kSideEffects) << s.prototype;
        EXPECT_TRUE(s.flags & kUsesTextures) << s.prototype;
    }
    for (const char* name : {"texture", "environment", "shadow", "textureinfo"})
        for (const BuiltinSignature& s : get(name).signatures) EXPECT_TRUE(s.flags & kUsesTextures) << s.prototype;
    // One set of coordinates is filtered by its derivatives, four are not;
    // without coordinates texture() reads s and t.
    EXPECT_TRUE(signature("texture", "color texture(string name, float s, float t, params...)").flags &
                kNeedsDerivatives);
    EXPECT_FALSE(signature("texture", "color texture(string name, float s, float t, params...)").flags &
                 kAlwaysVarying);
    EXPECT_TRUE(signature("texture", "float texture(string name, params...)").flags & kAlwaysVarying);
    EXPECT_FALSE(
        signature("shadow", "float shadow(string name, point P1, point P2, point P3, point P4, params...)").flags &
        kNeedsDerivatives);
    EXPECT_TRUE(signature("filterstep", "float filterstep(float edge, float s1, params...)").flags &
                kNeedsDerivatives);
    EXPECT_FALSE(signature("filterstep", "float filterstep(float edge, float s1, float s2, params...)").flags &
                 kNeedsDerivatives);
    // faceforward(N, I) compares against the global Ng.
    EXPECT_TRUE(signature("faceforward", "vector faceforward(vector N, vector I)").flags & kAlwaysVarying);
    EXPECT_FALSE(signature("faceforward", "vector faceforward(vector N, vector I, vector Nref)").flags &
                 kAlwaysVarying);
    for (const char* name : {"attribute", "option", "rendererinfo", "shadername"})
        EXPECT_TRUE(get(name).any_has(kQueriesHost)) << name;
    EXPECT_EQ(signature("transform", "point transform(matrix m, point p)").flags, kNoFlags);
    EXPECT_TRUE(signature("transform", "point transform(string tospace, point p)").flags & kQueriesHost);
    for (const char* pure : {"sin", "pow", "mix", "smoothstep", "spline", "ptlined", "reflect", "ctransform", "comp",
                             "concat", "match", "determinant"})
        EXPECT_FALSE(get(pure).any_has(~uint32_t(kExtension | kDialectOnly))) << pure;
}

// Whether some signature of `b` takes `n` arguments.
bool takes_argument_count(const Builtin& b, size_t n) {
    for (const BuiltinSignature& s : b.signatures) {
        size_t fixed = 0;
        const BuiltinParam* tail = nullptr;
        for (const BuiltinParam& p : s.params) {
            if (p.kind == ParamKind::Single || p.kind == ParamKind::AnyType) ++fixed;
            else tail = &p;
        }
        if (n == fixed) return true;
        if (!tail || n < fixed) continue;
        if (tail->kind != ParamKind::OptionPairs || (n - fixed) % 2 == 0) return true;
    }
    return false;
}

// Every builtin call in /work/shared/seed-shaders (*.sl, *.h), with each
// argument count used there; user functions (bias, gain, sqr, brdf, fbm4,
// vector2color, myfunc), the BAKE macro, casts and the plugin's declip are
// left out.
TEST(StandardRegistry, SeedShaderCalls) {
    struct Call {
        const char* name;
        size_t args;
    };
    const Call calls[] = {
        {"Du", 1}, {"Dv", 1}, {"acos", 1}, {"ambient", 0}, {"attribute", 2}, {"bake", 4},
        {"clamp", 3}, {"comp", 2}, {"concat", 4}, {"degrees", 1}, {"diffuse", 1}, {"environment", 2},
        {"environment", 6}, {"exp", 1}, {"faceforward", 2}, {"isindirectray", 0}, {"length", 1}, {"lightsource", 2},
        {"log", 1}, {"match", 2}, {"max", 2}, {"mix", 3}, {"noise", 2}, {"normalize", 1},
        {"option", 2}, {"pow", 2}, {"radians", 1}, {"random", 0}, {"rayhittest", 4}, {"raylevel", 0},
        {"reflect", 2}, {"rotate", 3}, {"rotate", 4}, {"shadow", 2}, {"shadow", 4}, {"smoothstep", 3},
        {"specular", 3}, {"sqrt", 1}, {"surface", 2}, {"texture", 3}, {"transform", 2}, {"transform", 3},
        {"vtransform", 2}, {"xcomp", 1}, {"ycomp", 1},
    };
    for (const Call& c : calls) {
        const Builtin* b = standard().find(c.name);
        ASSERT_NE(b, nullptr) << c.name;
        EXPECT_TRUE(takes_argument_count(*b, c.args)) << c.name << " with " << c.args << " arguments";
    }
}

TEST(StandardRegistry, ArgumentCountHelperCanSayNo) {
    // So that SeedShaderCalls would notice a missing form.
    EXPECT_FALSE(takes_argument_count(get("ptlined"), 2));
    EXPECT_FALSE(takes_argument_count(get("shadow"), 3));  // an option name without its value
    EXPECT_FALSE(takes_argument_count(get("min"), 1));
    EXPECT_TRUE(takes_argument_count(get("min"), 7));
}

}  // namespace
}  // namespace sheen
