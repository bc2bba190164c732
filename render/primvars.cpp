// Primitive variables: which values of a request's parameter list reach each
// corner of a surface, and their interpolation when a grid is diced.
#include "geometry.h"

#include <fmt/format.h>

namespace sheen::render {

namespace {

// The cubic basis weights of a parameter value: [t^3 t^2 t 1] M, whose
// rows (as RIB writes them) are GLM's columns m[0..3] here (standard_basis).
glm::vec4 cubic_weights(const glm::mat4& m, float t) { return t * t * t * m[0] + t * t * m[1] + t * m[2] + m[3]; }

bool is_geometry(const std::string& name) { return name == "P" || name == "Pw" || name == "Pz" || name == "N"; }

}  // namespace

void Primvar::interpolate(const float* u, const float* v, int n, float* out) const {
    int size = decl.size();
    switch (interp) {
    case Interp::Constant:
        for (int c = 0; c < size; ++c)
            for (int i = 0; i < n; ++i) out[c * n + i] = values[size_t(c)];
        break;
    case Interp::Bilinear:
        for (int i = 0; i < n; ++i) {
            float w[4] = {(1 - u[i]) * (1 - v[i]), u[i] * (1 - v[i]), (1 - u[i]) * v[i], u[i] * v[i]};
            for (int c = 0; c < size; ++c) {
                float s = 0;
                for (int k = 0; k < 4; ++k) s += w[k] * values[size_t(k * size + c)];
                out[c * n + i] = s;
            }
        }
        break;
    case Interp::Bicubic:
        for (int i = 0; i < n; ++i) {
            glm::vec4 wu = cubic_weights(ubasis, u[i]), wv = cubic_weights(vbasis, v[i]);
            for (int c = 0; c < size; ++c) {
                float s = 0;
                for (int b = 0; b < 4; ++b)
                    for (int a = 0; a < 4; ++a) s += wu[a] * wv[b] * values[size_t((b * 4 + a) * size + c)];
                out[c * n + i] = s;
            }
        }
        break;
    }
}

std::vector<Primvar> make_primvars(const ParamList& params, const PrimvarLayout& layout) {
    std::vector<Primvar> vars;
    for (const Param& p : params.params) {
        if (is_geometry(p.name)) continue;
        if (!p.declared)
            throw RibError(fmt::format("primitive variable \"{}\" is not declared (Declare it or write its type, "
                                       "\"varying float {}\")",
                                       p.name, p.name));
        if (p.decl.type == VarType::String) {
            if (p.decl.cls != VarClass::Constant && p.decl.cls != VarClass::Uniform)
                throw RibError(fmt::format("string primitive variable \"{}\" must be constant or uniform", p.name));
        }
        Primvar v;
        v.name = p.name;
        v.decl = p.decl;
        int size = p.decl.size();
        const std::vector<float>& data = p.floats;
        size_t count = p.decl.type == VarType::String ? p.strings.size() : data.size() / size_t(size);
        auto need = [&](int expected, const char* cls) {
            if (int(count) != expected)
                throw RibError(fmt::format("{} variable \"{}\" has {} values, expected {}", cls, p.name, count,
                                           expected));
        };
        auto take = [&](int index) {
            for (int c = 0; c < size; ++c) v.values.push_back(data[size_t(index * size + c)]);
        };
        switch (p.decl.cls) {
        case VarClass::Constant:
            need(1, "constant");
            if (p.decl.type != VarType::String) take(0);
            break;
        case VarClass::Uniform:
            need(layout.uniform_count, "uniform");
            if (p.decl.type != VarType::String) take(layout.face);
            break;
        case VarClass::Varying:
            need(layout.varying_count, "varying");
            v.interp = Primvar::Interp::Bilinear;
            for (int k : layout.corners) take(k);
            break;
        case VarClass::FaceVarying:
            need(layout.facevarying_count, "facevarying");
            v.interp = Primvar::Interp::Bilinear;
            for (int k : layout.facevarying) take(k);
            break;
        case VarClass::Vertex:
            need(layout.vertex_count, "vertex");
            if (!layout.bicubic_vertices.empty()) {
                v.interp = Primvar::Interp::Bicubic;
                v.ubasis = layout.ubasis;
                v.vbasis = layout.vbasis;
                for (int k : layout.bicubic_vertices) take(k);
            } else {
                v.interp = Primvar::Interp::Bilinear;
                for (int k : layout.vertex_corners) take(k);
            }
            break;
        }
        if (p.decl.type == VarType::String) continue;  // strings reach shaders as uniform parameters (not yet)
        vars.push_back(std::move(v));
    }
    return vars;
}

}  // namespace sheen::render
