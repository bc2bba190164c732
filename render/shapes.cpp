#include "shapes.h"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>

namespace sheen::render {

SurfacePoint Quadric::eval(float u, float v) const {
    float theta = u * sweep, ct = std::cos(theta), st = std::sin(theta);
    SurfacePoint s;
    switch (kind) {
    case Kind::Sphere: {
        // phi from asin(zmin/r) to asin(zmax/r), clamped to the poles.
        float r = a;
        float phimin = std::asin(std::clamp(b / r, -1.f, 1.f)), phimax = std::asin(std::clamp(c / r, -1.f, 1.f));
        float phi = phimin + v * (phimax - phimin), cp = std::cos(phi), sp = std::sin(phi);
        s.P = {r * ct * cp, r * st * cp, r * sp};
        s.dPdu = {-sweep * r * st * cp, sweep * r * ct * cp, 0};
        s.dPdv = glm::vec3(-r * ct * sp, -r * st * sp, r * cp) * (phimax - phimin);
        break;
    }
    case Kind::Cylinder: {
        float r = a;
        s.P = {r * ct, r * st, b + v * (c - b)};
        s.dPdu = {-sweep * r * st, sweep * r * ct, 0};
        s.dPdv = {0, 0, c - b};
        break;
    }
    case Kind::Cone: {
        float h = a, r = b * (1 - v);
        s.P = {r * ct, r * st, v * h};
        s.dPdu = {-sweep * r * st, sweep * r * ct, 0};
        s.dPdv = {-b * ct, -b * st, h};
        break;
    }
    case Kind::Disk: {
        float h = a, r = b * (1 - v);
        s.P = {r * ct, r * st, h};
        s.dPdu = {-sweep * r * st, sweep * r * ct, 0};
        s.dPdv = {-b * ct, -b * st, 0};
        break;
    }
    case Kind::Paraboloid: {
        // z from zmin to zmax, radius rmax * sqrt(z / zmax).
        float rmax = a, zmin = b, zmax = c;
        float z = zmin + v * (zmax - zmin), r = rmax * std::sqrt(std::max(z / zmax, 0.f));
        float drdz = z > 0 ? rmax / (2 * std::sqrt(z * zmax)) : 0;
        s.P = {r * ct, r * st, z};
        s.dPdu = {-sweep * r * st, sweep * r * ct, 0};
        s.dPdv = glm::vec3(drdz * ct, drdz * st, 1) * (zmax - zmin);
        break;
    }
    case Kind::Hyperboloid: {
        // The line from p1 to p2 swept about z.
        glm::vec3 p = p1 + v * (p2 - p1), dp = p2 - p1;
        s.P = {p.x * ct - p.y * st, p.x * st + p.y * ct, p.z};
        s.dPdu = {sweep * (-p.x * st - p.y * ct), sweep * (p.x * ct - p.y * st), 0};
        s.dPdv = {dp.x * ct - dp.y * st, dp.x * st + dp.y * ct, dp.z};
        break;
    }
    case Kind::Torus: {
        float rmaj = a, rmin = b, phimin = c, phimax = d;
        float phi = phimin + v * (phimax - phimin), cp = std::cos(phi), sp = std::sin(phi);
        float r = rmaj + rmin * cp;
        s.P = {r * ct, r * st, rmin * sp};
        s.dPdu = {-sweep * r * st, sweep * r * ct, 0};
        s.dPdv = glm::vec3(-rmin * sp * ct, -rmin * sp * st, rmin * cp) * (phimax - phimin);
        break;
    }
    }
    return s;
}

SurfacePoint BilinearPatch::eval(float u, float v) const {
    glm::vec3 bottom = glm::mix(P[0], P[1], u), top = glm::mix(P[2], P[3], u);
    return {glm::mix(bottom, top, v), glm::mix(P[1] - P[0], P[3] - P[2], v), top - bottom};
}

namespace {

// [t^3 t^2 t 1] M and its derivative [3t^2 2t 1 0] M: the weights of the
// four control values. M's rows (as RIB writes them) are GLM's columns m[0..3].
void weights(const glm::mat4& m, float t, glm::vec4& w, glm::vec4& dw) {
    w = t * t * t * m[0] + t * t * m[1] + t * m[2] + m[3];
    dw = 3 * t * t * m[0] + 2 * t * m[1] + m[2];
}

}  // namespace

SurfacePoint BicubicPatch::eval(float u, float v) const {
    glm::vec4 wu, dwu, wv, dwv;
    weights(ubasis, u, wu, dwu);
    weights(vbasis, v, wv, dwv);
    SurfacePoint s{glm::vec3(0), glm::vec3(0), glm::vec3(0)};
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) {
            const glm::vec3& p = P[size_t(j * 4 + i)];
            s.P += wu[i] * wv[j] * p;
            s.dPdu += dwu[i] * wv[j] * p;
            s.dPdv += wu[i] * dwv[j] * p;
        }
    return s;
}

SurfacePoint CurveSegment::eval(float u, float v) const {
    glm::vec3 C, dC;
    if (cubic) {
        glm::vec4 w, dw;
        weights(basis, v, w, dw);
        C = w[0] * P[0] + w[1] * P[1] + w[2] * P[2] + w[3] * P[3];
        dC = dw[0] * P[0] + dw[1] * P[1] + dw[2] * P[2] + dw[3] * P[3];
    } else {
        C = glm::mix(P[0], P[1], v);
        dC = P[1] - P[0];
    }
    glm::vec3 across = has_normals ? glm::mix(N0, N1, v) : (perspective ? C : glm::vec3(0, 0, 1));
    glm::vec3 side = glm::cross(dC, across);
    float len = glm::length(side);
    side = len > 0 ? side / len : glm::vec3(1, 0, 0);
    float width = glm::mix(width0, width1, v);
    return {C + (u - 0.5f) * width * side, width * side, dC};
}

SurfacePoint PointDisk::eval(float u, float v) const {
    // Two axes across the line of sight through the centre.
    glm::vec3 view = perspective ? glm::normalize(centre) : glm::vec3(0, 0, 1);
    // (x, y) turns so that dPdu x dPdv faces the eye.
    glm::vec3 x = glm::normalize(glm::cross(glm::vec3(0, 1, 0), view)), y = glm::cross(x, view);
    constexpr float two_pi = 6.28318530718f;
    float theta = u * two_pi, r = radius * (1 - v), c = std::cos(theta), s = std::sin(theta);
    return {centre + r * (c * x + s * y), two_pi * r * (-s * x + c * y), -radius * (c * x + s * y)};
}

bool standard_basis(const std::string& name, glm::mat4& basis, int& step) {
    struct Entry {
        const char* name;
        float scale;
        float m[16];
        int step;
    };
    static const Entry table[] = {
        {"bezier", 1, {-1, 3, -3, 1, 3, -6, 3, 0, -3, 3, 0, 0, 1, 0, 0, 0}, 3},
        {"b-spline", 1.f / 6, {-1, 3, -3, 1, 3, -6, 3, 0, -3, 0, 3, 0, 1, 4, 1, 0}, 1},
        {"catmull-rom", 0.5f, {-1, 3, -3, 1, 2, -5, 4, -1, -1, 0, 1, 0, 0, 2, 0, 0}, 1},
        {"hermite", 1, {2, 1, -2, 1, -3, -2, 3, -1, 0, 1, 0, 0, 1, 0, 0, 0}, 2},
        {"power", 1, {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}, 4},
    };
    for (const Entry& e : table) {
        if (name != e.name) continue;
        basis = e.scale * glm::make_mat4(e.m);  // the table's row r is GLM's column basis[r]
        step = e.step;
        return true;
    }
    return false;
}

}  // namespace sheen::render
