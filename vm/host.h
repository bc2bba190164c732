// What a renderer (or slrun, or Python) gives the runtime: named coordinate
// systems, the clipping planes, a sink for printf and one for run-time
// errors. Lights, textures and rays join this interface with their issues.
#pragma once

#include "typedesc.h"

#include <array>
#include <map>
#include <string>
#include <vector>

namespace sheen {

class TextureServices;  // shadeops/texture_services.h
class RayHost;

// A value of host data: numbers (every component of every element) or strings.
struct HostValue {
    std::vector<float> floats;
    std::vector<std::string> strings;
};

// Puts a host datum into a kernel's result of `type` (every element; strings
// interned); false when it does not fit (a string for a float, 2 numbers
// for a point).
bool store_host_value(const HostValue& v, TypeDesc type, float* floats, const std::string** strings);

struct RuntimeError {
    std::string file;  // the shader's source file
    int line = 0;
    std::string message;
};

class ShadingHost {
public:
    virtual ~ShadingHost() = default;
    // printf output of shaders.
    virtual void print(const std::string& text) = 0;
    // A run-time error of a shader, with its source position.
    virtual void error(const RuntimeError& e) = 0;
    // A warning of a shader (a texture the host cannot read, ...).
    virtual void warning(const RuntimeError& w) = 0;
    // The data attribute(), option() and rendererinfo() return: `kind` is the
    // function's name. False when the host has no such datum.
    virtual bool query(const std::string& kind, const std::string& name, HostValue& value) = 0;
    // The matrix taking points from "current" space to `space`, row-major with
    // points as row vectors (p' = p * M); false if the host knows no such space.
    virtual bool current_to(const std::string& space, std::array<float, 16>& m) = 0;
    // The camera-space depth of the near and far clipping planes (for depth()).
    virtual void clipping(float& near, float& far) = 0;
    // The texture system for texture(), environment(), shadow() and
    // textureinfo(); null: lookups give their fill value with a warning.
    // A host that wraps another (a light's) forwards it.
    virtual TextureServices* textures() { return nullptr; }
    // The ray tracer answering trace, occlusion, gather, ... (shadeops/ray_host.h),
    // or nullptr: the queries then answer their documented defaults (docs/rays.md).
    virtual RayHost* rays() { return nullptr; }
};

// A host for tools and tests: current space is camera space; "world",
// "object", "shader" and the host's own spaces are what set_space() gave
// (identity unless set); "screen", "raster" and "NDC" come from a 90-degree
// perspective projection onto a square image of the given resolution.
// printf goes to stdout and errors to stderr, unless redirected.
class DefaultHost : public ShadingHost {
public:
    DefaultHost();
    void set_space(const std::string& name, const std::array<float, 16>& current_to_space) {
        spaces_[name] = current_to_space;
    }
    void set_resolution(int xres, int yres);
    void set_clipping(float near, float far) { near_ = near, far_ = far; }
    // What attribute("name", v) and option("name", v) find.
    void set_attribute(const std::string& name, HostValue v) { data_["attribute:" + name] = std::move(v); }
    void set_option(const std::string& name, HostValue v) { data_["option:" + name] = std::move(v); }

    void print(const std::string& text) override;
    void error(const RuntimeError& e) override;
    void warning(const RuntimeError& w) override;
    // rendererinfo gives "renderer" ("Sheen"), "version" (4 numbers) and "versionstring".
    bool query(const std::string& kind, const std::string& name, HostValue& value) override;
    bool current_to(const std::string& space, std::array<float, 16>& m) override;
    void clipping(float& near, float& far) override { near = near_, far = far_; }
    // The process's OpenImageIO texture system, loaded on first use (texture_loader.h).
    TextureServices* textures() override;

    int error_count() const { return errors_; }

private:
    std::map<std::string, std::array<float, 16>> spaces_;
    std::map<std::string, HostValue> data_;  // "kind:name"

    float near_ = 0.1f, far_ = 1000.f;
    int errors_ = 0;
};

// Host answers that hold for a whole frame: specialization folds option()
// and rendererinfo() calls with them. attribute() is never folded, since
// one instance can shade primitives of different attributes.
struct FrameQueries {
    ShadingHost* host = nullptr;
};

}  // namespace sheen
