// What a renderer (or slrun, or Python) gives the runtime: named coordinate
// systems, the clipping planes, a sink for printf and one for run-time
// errors. Lights, textures and rays join this interface with their issues.
#pragma once

#include <array>
#include <map>
#include <string>

namespace sheen {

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
    // The matrix taking points from "current" space to `space`, row-major with
    // points as row vectors (p' = p * M); false if the host knows no such space.
    virtual bool current_to(const std::string& space, std::array<float, 16>& m) = 0;
    // The camera-space depth of the near and far clipping planes (for depth()).
    virtual void clipping(float& near, float& far) = 0;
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

    void print(const std::string& text) override;
    void error(const RuntimeError& e) override;
    bool current_to(const std::string& space, std::array<float, 16>& m) override;
    void clipping(float& near, float& far) override { near = near_, far = far_; }

    int error_count() const { return errors_; }

private:
    std::map<std::string, std::array<float, 16>> spaces_;
    float near_ = 0.1f, far_ = 1000.f;
    int errors_ = 0;
};

}  // namespace sheen
