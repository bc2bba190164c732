// The C++ API (include/sheen/sheen.hpp) as a host sees it: only the public
// header and libsheen. Values are checked against the shaders' formulas
// computed here; examples/cpp_host covers rays, textures and attributes.
#include <sheen/sheen.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace {

std::string stdlib(const char* name) { return std::string(SHEEN_STDLIB_DIR) + "/" + name; }

TEST(CppApi, VersionsAgree) {
    EXPECT_EQ(sheen::Context::api_version(), SHEEN_API_VERSION);
    EXPECT_FALSE(sheen::Context::version_string().empty());
}

TEST(CppApi, CompileErrorCarriesDiagnostics) {
    sheen::Context ctx;
    try {
        ctx.compile("bad.sl", "surface b() {\n  Ci = nosuch;\n}\n");
        FAIL() << "compiled";
    } catch (const sheen::CompileError& e) {
        ASSERT_EQ(e.diagnostics().size(), 1u);
        const sheen::Diagnostic& d = e.diagnostics()[0];
        EXPECT_EQ(d.file, "bad.sl");
        EXPECT_EQ(d.line, 2);
        EXPECT_EQ(d.column, 8);
        EXPECT_EQ(d.severity, SHEEN_ERROR);
        EXPECT_NE(d.message.find("nosuch"), std::string::npos);
        EXPECT_EQ(e.status(), SHEEN_ERR_COMPILE);
        EXPECT_NE(std::string(e.what()).find("bad.sl:2:8: error"), std::string::npos);
    }
}

TEST(CppApi, ShaderMasterReportsWhatSltellDoes) {
    sheen::Context ctx;
    sheen::CompileOptions o;
    o.defines = {"UNUSED=1"};
    sheen::ShaderMaster plastic = ctx.compile_file(stdlib("plastic.sl"), o);
    EXPECT_EQ(plastic.name(), "plastic");
    EXPECT_EQ(plastic.kind(), "surface");
    std::vector<sheen::ParamInfo> params = plastic.params();
    ASSERT_EQ(params.size(), 5u);
    EXPECT_EQ(params[4].name, "specularcolor");
    EXPECT_EQ(params[4].type, "color");
    EXPECT_FALSE(params[4].output);
    EXPECT_NE(plastic.needs_json().find("\"calls_lights\":true"), std::string::npos);
    // Written and loaded back, the object text is the same.
    plastic.write("cpp_api_test_plastic.slo");
    sheen::ShaderMaster again = ctx.load("cpp_api_test_plastic.slo");
    EXPECT_EQ(again.object_text(), plastic.object_text());
    std::remove("cpp_api_test_plastic.slo");
    try {
        ctx.load("no/such.slo");
        FAIL() << "loaded";
    } catch (const sheen::Error& e) {
        EXPECT_EQ(e.status(), SHEEN_ERR_FILE);
    }
}

// plastic with Ks 0 and Kd 1 under a point light of intensity 4 whose
// shader space is moved to z = -2: diffuse = 4 / |L|^2 * cos, at points
// (x, 0, 1) facing the eye.
TEST(CppApi, ShadesUnderLightsAgainstTheFormula) {
    sheen::Context ctx;
    sheen::ShaderMaster plastic = ctx.compile_file(stdlib("plastic.sl"));
    sheen::ShaderMaster point = ctx.compile_file(stdlib("pointlight.sl"));
    sheen::Instance light(point);
    light.set("intensity", 4.f);
    sheen::Lights lights(ctx);
    lights.add(light, sheen::Matrix{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 2, 1});
    sheen::Instance surface(plastic);
    surface.set("Ks", 0.f);
    surface.set("Kd", std::vector<float>{1.f});
    surface.specialize();
    const int n = 4;
    std::vector<float> P(3 * n), N(3 * n, 0.f);
    for (int i = 0; i < n; ++i) P[i] = 0.5f * float(i), P[n + i] = 0, P[2 * n + i] = 1, N[2 * n + i] = -1;
    sheen::Grid grid = sheen::Grid::batch(ctx, n);
    EXPECT_EQ(grid.npoints(), n);
    grid.set_varying("P", P);
    grid.set_varying("I", P);
    grid.set_varying("N", N);
    grid.set_varying("Ng", N);
    grid.set_uniform("Cs", {1, 1, 1});
    grid.set_uniform("Os", {1, 1, 1});
    sheen::Execution exec(surface);
    ASSERT_TRUE(exec.run(grid, &lights));
    EXPECT_EQ(exec.comps("Ci"), 3);
    std::vector<float> Ci = exec.output("Ci");
    ASSERT_EQ(Ci.size(), size_t(3 * n));
    for (int i = 0; i < n; ++i) {
        double x = 0.5 * i, l2 = x * x + 9, want = 4 / l2 * 3 / std::sqrt(l2);
        EXPECT_NEAR(Ci[i], want, 1e-6);
        EXPECT_NEAR(Ci[2 * n + i], want, 1e-6);
    }
    // Without the lights, nothing lights it.
    ASSERT_TRUE(exec.run(grid));
    EXPECT_EQ(exec.output("Ci")[0], 0.f);
}

TEST(CppApi, BadArgumentsThrow) {
    sheen::Context ctx;
    sheen::ShaderMaster plastic = ctx.compile_file(stdlib("plastic.sl"));
    sheen::Instance surface(plastic);
    try {
        surface.set("nosuch", 1.f);
        FAIL() << "set";
    } catch (const sheen::Error& e) {
        EXPECT_EQ(e.status(), SHEEN_ERR_ARGUMENT);
        EXPECT_NE(std::string(e.what()).find("nosuch"), std::string::npos);
    }
    sheen::Grid grid = sheen::Grid::grid(ctx, 3, 2);
    EXPECT_EQ(grid.npoints(), 6);
    EXPECT_THROW(grid.set_varying("P", std::vector<float>(7)), sheen::Error);  // no whole planes
    sheen::Execution exec(surface);
    EXPECT_THROW(exec.output("Ci_nosuch"), sheen::Error);
}

// Whether g.bind_varying(name, a temporary vector) compiles (it must not:
// the grid would read freed floats).
template <class G, class = void>
struct BindsTemporary : std::false_type {};
template <class G>
struct BindsTemporary<G, std::void_t<decltype(std::declval<G&>().bind_varying("u", std::vector<float>{}))>>
    : std::true_type {};
static_assert(!BindsTemporary<sheen::Grid>::value, "Grid::bind_varying takes no temporary");

// Grid::bind_varying views the host's planes: a value changed between runs
// is what the next run reads, with no bind in between; set_varying copies.
TEST(CppApi, BoundOutputsAreShadedInTheHostsPlanes) {
    sheen::Context ctx;
    sheen::ShaderMaster m = ctx.compile("outs.sl", "surface outs(output varying float o = 0) {\n"
                                                   "    o = 2 * u; Ci = color(u, v, 1);\n}\n");
    sheen::Instance inst(m);
    sheen::Execution exec(inst);
    const int n = 3;
    sheen::Grid grid = sheen::Grid::batch(ctx, n);
    std::vector<float> u = {0.5f, 1, 2}, v = {3, 4, 5}, o(n), ci(3 * n);
    grid.bind_varying("u", u);
    grid.bind_varying("v", v);
    grid.bind_output("o", o);
    grid.bind_output("Ci", ci.data(), 3);
    ASSERT_TRUE(exec.run(grid));
    EXPECT_EQ(o, (std::vector<float>{1, 2, 4}));
    EXPECT_EQ(ci, (std::vector<float>{0.5f, 1, 2, 3, 4, 5, 1, 1, 1}));
    grid.unbind_output("o");
    std::fill(o.begin(), o.end(), -1.f);
    ASSERT_TRUE(exec.run(grid));
    EXPECT_EQ(o, (std::vector<float>(n, -1.f)));
    EXPECT_EQ(exec.output("o"), (std::vector<float>{1, 2, 4}));
    std::vector<float> wrong(n);
    grid.bind_output("Ci", wrong);  // one plane for a color
    EXPECT_THROW(exec.run(grid), sheen::Error);
}

TEST(CppApi, BindVaryingViewsTheHostsPlanes) {
    sheen::Context ctx;
    sheen::ShaderMaster m =
        ctx.compile("view.sl", "surface view(output varying float o = 0; output varying color c = 0) {\n"
                               "    o = 2 * u + v; c = color(N);\n}\n");
    sheen::Instance inst(m);
    sheen::Execution exec(inst);
    const int n = 4;
    sheen::Grid grid = sheen::Grid::batch(ctx, n);
    std::vector<float> u = {0.125f, 0.25f, 0.5f, 1}, v = {10, 20, 30, 40};
    float N[3 * n] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};  // planes: x of every point, then y, then z
    grid.bind_varying("u", u);
    grid.set_varying("v", v);
    grid.bind_varying("N", N, 3);
    ASSERT_TRUE(exec.run(grid));
    EXPECT_EQ(exec.output("o"), (std::vector<float>{10.25f, 20.5f, 31, 42}));
    u[0] = 3, u[3] = -1;  // seen by the next run: a view
    v[0] = 100;           // not seen: set_varying copied
    N[4] = -5;            // y of point 0
    ASSERT_TRUE(exec.run(grid));
    EXPECT_EQ(exec.output("o"), (std::vector<float>{16, 20.5f, 31, 38}));
    float c[3 * n];
    exec.output("c", c, 3 * n);  // into the host's own array
    EXPECT_EQ(c[0], 1.f);
    EXPECT_EQ(c[4], -5.f);
    EXPECT_EQ(c[11], 12.f);
    EXPECT_THROW(exec.output("c", c, 3 * n - 1), sheen::Error);  // too small
    // Bound again, the grid views the new planes.
    std::vector<float> u2 = {1, 1, 1, 1};
    grid.bind_varying("u", u2);
    ASSERT_TRUE(exec.run(grid));
    EXPECT_EQ(exec.output("o")[0], 12.f);
    std::vector<float> five(5);
    EXPECT_THROW(grid.bind_varying("u", five), sheen::Error);  // no whole planes
    EXPECT_THROW(grid.bind_varying("u", nullptr, 1), sheen::Error);
}

// The default spaces, which a Host::current_to may build on.
TEST(CppApi, DefaultSpaces) {
    sheen::Context ctx;
    sheen::Matrix m{};
    ASSERT_TRUE(ctx.default_space("world", m));
    EXPECT_EQ(m, (sheen::Matrix{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}));
    ctx.set_space("world", {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 1, 0, 0, 1});
    ASSERT_TRUE(ctx.default_space("world", m));
    EXPECT_EQ(m[0], 2.f);
    EXPECT_EQ(m[12], 1.f);
    EXPECT_FALSE(ctx.default_space("nosuch", m));
    // raster of a 90-degree camera onto 640 x 640: the point (0, 0, 1) on the axis is the image's centre.
    ASSERT_TRUE(ctx.default_space("raster", m));
    float x = m[8] + m[12], y = m[9] + m[13], w = m[11] + m[15];
    EXPECT_NEAR(x / w, 320, 1e-3);
    EXPECT_NEAR(y / w, 320, 1e-3);
    // (1, 1, 1) is 45 degrees right and up: the top right corner (raster y runs down).
    x = m[0] + m[4] + m[8] + m[12], y = m[1] + m[5] + m[9] + m[13], w = m[3] + m[7] + m[11] + m[15];
    EXPECT_NEAR(x / w, 640, 1e-3);
    EXPECT_NEAR(y / w, 0, 1e-3);
}

// Images through OpenImageIO: a written file, and a write that cannot succeed.
TEST(CppApi, WriteImage) {
    sheen::Context ctx;
    const float pixels[2 * 2 * 3] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1};
    ctx.write_image("cpp_api_test_image.exr", 2, 2, 3, pixels);
    std::FILE* f = std::fopen("cpp_api_test_image.exr", "rb");
    ASSERT_NE(f, nullptr);
    char magic[4] = {};
    EXPECT_EQ(std::fread(magic, 1, 4, f), 4u);
    std::fclose(f);
    std::remove("cpp_api_test_image.exr");
    EXPECT_EQ(std::string(magic, 4), std::string("\x76\x2f\x31\x01", 4));  // OpenEXR's magic number
    try {
        ctx.write_image("no/such/folder/x.exr", 2, 2, 3, pixels);
        FAIL() << "wrote";
    } catch (const sheen::Error& e) {
        EXPECT_EQ(e.status(), SHEEN_ERR_FILE);
    }
}

TEST(CppApi, ReadImageGivesWhatWasWritten) {
    sheen::Context ctx;
    const float pixels[2 * 1 * 3] = {0.5f, 0.25f, 2, 3, 4, 0.125f};
    ctx.write_image("cpp_api_test_read.exr", 2, 1, 3, pixels);
    sheen::Image image = ctx.read_image("cpp_api_test_read.exr");
    std::remove("cpp_api_test_read.exr");
    ASSERT_EQ(image.width(), 2);
    ASSERT_EQ(image.height(), 1);
    ASSERT_EQ(image.channels(), 3);
    EXPECT_EQ(std::vector<float>(image.pixels(), image.pixels() + 6), std::vector<float>(pixels, pixels + 6));
    EXPECT_THROW(ctx.read_image("no/such/image.exr"), sheen::Error);
}

// A master compiled on one context, shaded on another (of its own host);
// the outputs listed, a uniform one read as its value, a string output;
// and the master loaded from its object text.
TEST(CppApi, OutputsOfAnInstanceOnAnotherContext) {
    sheen::Context compiler;
    sheen::ShaderMaster m = compiler.compile(
        "outs.sl", "surface outs(output uniform float k = 0; output varying float twice = 0;\n"
                   "             output uniform string tag = \"\") { k = 3; twice = 2 * u; tag = \"ok\"; }");
    sheen::Context ctx;
    sheen::Instance inst(ctx, m);
    sheen::Grid grid = sheen::Grid::batch(ctx, 2);
    const float u[2] = {0.5f, 4};
    grid.bind_varying("u", u, 1);
    sheen::Execution exec(inst);
    ASSERT_TRUE(exec.run(grid));
    std::vector<sheen::OutputInfo> outs = exec.outputs();
    ASSERT_EQ(outs.size(), 3u);
    EXPECT_EQ(outs[0].name, "k");
    EXPECT_FALSE(outs[0].varying);
    EXPECT_EQ(outs[1].name, "twice");
    EXPECT_TRUE(outs[1].varying);
    EXPECT_EQ(outs[2].type, "string");
    float k = 0;
    exec.output("k", &k, 1);
    EXPECT_EQ(k, 3);
    EXPECT_EQ(exec.output("twice"), (std::vector<float>{1, 8}));
    EXPECT_EQ(exec.output_strings("tag", true), std::vector<std::string>{"ok"});
    EXPECT_EQ(exec.output_strings("tag"), (std::vector<std::string>{"ok", "ok"}));
    sheen::ShaderMaster again = ctx.load_text(m.object_text());
    EXPECT_EQ(again.name(), "outs");
    EXPECT_NE(again.info_json().find("\"parameters\""), std::string::npos);
    EXPECT_THROW(ctx.load_text("not object code"), sheen::Error);
}

// A plugin shadeop (testops' scaleby) is found through set_plugin_path only.
TEST(CppApi, PluginPath) {
    sheen::Context ctx;
    const std::string src = "surface plug(output varying float o = -1) { o = scaleby(u, 3); }\n";
    sheen::set_plugin_path({});
    EXPECT_THROW(ctx.compile("plug.sl", src), sheen::CompileError);
    sheen::set_plugin_path({SHEEN_TEST_PLUGIN_DIR});
    sheen::ShaderMaster m = ctx.compile("plug.sl", src);
    sheen::Instance inst(m);
    sheen::Grid grid = sheen::Grid::batch(ctx, 2);
    grid.set_varying("u", std::vector<float>{0.5f, 2});
    sheen::Execution exec(inst);
    ASSERT_TRUE(exec.run(grid));
    EXPECT_EQ(exec.output("o"), (std::vector<float>{1.5f, 6}));
    sheen::set_plugin_path({});
}

// A host that knows "lamp" space and a string option, counts what shaders
// print and report, and leaves the rest to the defaults.
class CountingHost : public sheen::Host {
public:
    std::string printed;
    int errors = 0, error_line = 0;
    void print(const char* text) override { printed += text; }
    void error(const char*, int line, const char*) override { ++errors, error_line = line; }
    bool current_to(const char* space, sheen::Matrix& m) override {
        if (std::string(space) != "lamp") return false;
        m = {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1};
        return true;
    }
    bool query(const char* kind, const char* name, sheen::Value& value) override {
        if (std::string(kind) != "option" || std::string(name) != "user:look") return false;
        value.set(std::string("wet"));
        return true;
    }
    void clipping(float& near_plane, float& far_plane) override { near_plane = 1, far_plane = 11; }
};

TEST(CppApi, HostMethodsAndTheirDefaults) {
    CountingHost host;
    sheen::Context ctx(host);
    ctx.set_space("world", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 3, 1});  // z + 3, a default space
    sheen::ShaderMaster m = ctx.compile("host.sl",
                                        "surface host(output varying float lz = -1, wz = -1, wet = -1, who = -1,\n"
                                        "             d = -1, bad = 0) {\n"
                                        "    lz = zcomp(transform(\"lamp\", point(1, 1, 1)));\n"
                                        "    wz = zcomp(transform(\"world\", point(1, 1, 1)));\n"
                                        "    string look = \"\", name = \"\";\n"
                                        "    if (option(\"user:look\", look) == 1 && look == \"wet\") wet = 1;\n"
                                        "    if (rendererinfo(\"renderer\", name) == 1 && name == \"Sheen\") who = 1;\n"
                                        "    d = depth(point(0, 0, 6));\n"
                                        "    printf(\"%g \", u);\n"
                                        "    float a[2] = {1, 2}; bad = a[u * 10];\n"
                                        "}\n");
    sheen::Instance inst(m);
    sheen::Grid grid = sheen::Grid::batch(ctx, 2);
    grid.set_varying("u", std::vector<float>{0, 0.5f});
    sheen::Execution exec(inst);
    EXPECT_FALSE(exec.run(grid));  // a[5]: a run-time error, reported to the host
    EXPECT_GE(host.errors, 1);
    EXPECT_EQ(host.error_line, 10);
    EXPECT_EQ(host.printed, "0 0.5 ");  // once per point, as u varies
    EXPECT_EQ(exec.output("lz")[0], 2.f);   // the host's space
    EXPECT_EQ(exec.output("wz")[0], 4.f);   // the default spaces, with set_space's world
    EXPECT_EQ(exec.output("wet")[0], 1.f);  // the host's option
    EXPECT_EQ(exec.output("who")[0], 1.f);  // the default rendererinfo
    EXPECT_NEAR(exec.output("d")[0], 0.5f, 1e-6f);  // (6 - 1) / (11 - 1)
}

}  // namespace
