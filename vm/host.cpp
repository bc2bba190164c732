#include "host.h"

#include "kernel.h"
#include "matrix_math.h"

#include <sheen/version.h>

#include <algorithm>
#include <cstdio>
#include <iostream>

namespace sheen {

bool store_host_value(const HostValue& v, TypeDesc type, float* floats, const std::string** strings) {
    size_t elements = size_t(std::max(1, type.arraylen));
    if (type.base == BaseType::String) {
        if (v.strings.size() != elements) return false;
        for (size_t e = 0; e < elements; ++e) strings[e] = intern(v.strings[e]);
        return true;
    }
    if (v.floats.size() != elements * size_t(type.components())) return false;
    std::copy(v.floats.begin(), v.floats.end(), floats);
    return true;
}

namespace {

using Matrix = std::array<float, 16>;

constexpr Matrix kIdentity = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

// a * b, a applied first (GLM's, through matrix_math).
Matrix multiply(const Matrix& a, const Matrix& b) {
    Matrix r;
    matrix_math::multiply(a.data(), b.data(), r.data());
    return r;
}

}  // namespace

DefaultHost::DefaultHost() {
    for (const char* name : {"current", "camera", "world", "object", "shader"}) spaces_[name] = kIdentity;
    set_resolution(640, 640);
    data_["rendererinfo:renderer"] = HostValue{{}, {"Sheen"}};
    data_["rendererinfo:version"] =
        HostValue{{SHEEN_VERSION_MAJOR, SHEEN_VERSION_MINOR, SHEEN_VERSION_PATCH, 0}, {}};
    data_["rendererinfo:versionstring"] = HostValue{{}, {SHEEN_VERSION_STRING}};
}

bool DefaultHost::query(const std::string& kind, const std::string& name, HostValue& value) {
    auto it = data_.find(kind + ":" + name);
    if (it == data_.end()) return false;
    value = it->second;
    return true;
}

void DefaultHost::warning(const RuntimeError& w) {
    std::cerr << w.file << ':' << w.line << ": warning: " << w.message << '\n';
}

// camera -> screen: a 90-degree perspective, depth mapped to [0,1] between
// the clipping planes; screen -> NDC: [-1,1] to [0,1] with y down; NDC -> raster: pixels.
void DefaultHost::set_resolution(int xres, int yres) {
    float n = near_, f = far_;
    Matrix screen = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, f / (f - n), 1, 0, 0, -f * n / (f - n), 0};
    Matrix ndc = {0.5f, 0, 0, 0, 0, -0.5f, 0, 0, 0, 0, 1, 0, 0.5f, 0.5f, 0, 1};
    Matrix raster = {float(xres), 0, 0, 0, 0, float(yres), 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    spaces_["screen"] = screen;
    spaces_["NDC"] = multiply(screen, ndc);
    spaces_["raster"] = multiply(spaces_["NDC"], raster);
}

void DefaultHost::print(const std::string& text) {
    std::fwrite(text.data(), 1, text.size(), stdout);
}

void DefaultHost::error(const RuntimeError& e) {
    ++errors_;
    std::cerr << e.file << ':' << e.line << ": error: " << e.message << '\n';
}

bool DefaultHost::current_to(const std::string& space, Matrix& m) {
    auto it = spaces_.find(space);
    if (it == spaces_.end()) return false;
    m = it->second;
    return true;
}

}  // namespace sheen
